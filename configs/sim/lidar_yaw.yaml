# The lidar is mounted 2 degrees (0.0349 rad) off its declared yaw.
extends: ../sim.yaml
effects: {lidar_mount_offset_xyyaw: [0.0, 0.0, 0.0349066]}
