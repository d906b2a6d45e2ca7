# The CI runs of tests/calib: short simulated logs, at most two SLAM passes.
extends: ../sim/calibrate.yaml
max_passes: 2
