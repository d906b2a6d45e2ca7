# The generation benchmark: a 360-beam lidar at 10 Hz, IMU at 200 Hz, encoders at 50 Hz.
extends: ../sim.yaml
lidar: {model: custom}
