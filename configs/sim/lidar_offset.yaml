# The lidar sits 5 cm further back and 3 cm left of where it is declared.
extends: ../sim.yaml
effects: {lidar_mount_offset_xyyaw: [-0.05, 0.03, 0.0]}
