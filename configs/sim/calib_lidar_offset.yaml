# For the calibrator: the lidar sits 4 cm further back and 3 cm left of where it is declared.
extends: ../sim.yaml
effects: {lidar_mount_offset_xyyaw: [-0.04, 0.03, 0.0]}
