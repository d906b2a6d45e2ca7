# configs/sim/wheel_radius.yaml (odometry curves left) with the GPS on, for the GPS test
# in tests/fusion/fusion_process_test.cpp.
extends: ../../configs/sim/wheel_radius.yaml
gps: {enabled: true}
