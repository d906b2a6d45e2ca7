# For the calibrator: the lidar is mounted 1.5 degrees (0.0261799 rad) off its declared yaw.
extends: ../sim.yaml
effects: {lidar_mount_offset_xyyaw: [0.0, 0.0, 0.0261799]}
