# The RobotAtFactory 4.0 field: 1.7 m x 1.2 m, origin in a corner, x along the long side.
# Floor markers 0-35 on a 6 x 6 grid, wall markers 50-65 standing on the four walls
# facing into the field (5 on each long wall, 3 on each short wall). Sizes are the black square.
width_m: 1.7
height_m: 1.2
dictionary: DICT_4X4_100
markers:
  - {id: 0, kind: floor, x_m: 0.1417, y_m: 0.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 1, kind: floor, x_m: 0.4250, y_m: 0.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 2, kind: floor, x_m: 0.7083, y_m: 0.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 3, kind: floor, x_m: 0.9917, y_m: 0.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 4, kind: floor, x_m: 1.2750, y_m: 0.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 5, kind: floor, x_m: 1.5583, y_m: 0.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 6, kind: floor, x_m: 0.1417, y_m: 0.3000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 7, kind: floor, x_m: 0.4250, y_m: 0.3000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 8, kind: floor, x_m: 0.7083, y_m: 0.3000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 9, kind: floor, x_m: 0.9917, y_m: 0.3000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 10, kind: floor, x_m: 1.2750, y_m: 0.3000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 11, kind: floor, x_m: 1.5583, y_m: 0.3000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 12, kind: floor, x_m: 0.1417, y_m: 0.5000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 13, kind: floor, x_m: 0.4250, y_m: 0.5000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 14, kind: floor, x_m: 0.7083, y_m: 0.5000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 15, kind: floor, x_m: 0.9917, y_m: 0.5000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 16, kind: floor, x_m: 1.2750, y_m: 0.5000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 17, kind: floor, x_m: 1.5583, y_m: 0.5000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 18, kind: floor, x_m: 0.1417, y_m: 0.7000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 19, kind: floor, x_m: 0.4250, y_m: 0.7000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 20, kind: floor, x_m: 0.7083, y_m: 0.7000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 21, kind: floor, x_m: 0.9917, y_m: 0.7000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 22, kind: floor, x_m: 1.2750, y_m: 0.7000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 23, kind: floor, x_m: 1.5583, y_m: 0.7000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 24, kind: floor, x_m: 0.1417, y_m: 0.9000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 25, kind: floor, x_m: 0.4250, y_m: 0.9000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 26, kind: floor, x_m: 0.7083, y_m: 0.9000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 27, kind: floor, x_m: 0.9917, y_m: 0.9000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 28, kind: floor, x_m: 1.2750, y_m: 0.9000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 29, kind: floor, x_m: 1.5583, y_m: 0.9000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 30, kind: floor, x_m: 0.1417, y_m: 1.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 31, kind: floor, x_m: 0.4250, y_m: 1.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 32, kind: floor, x_m: 0.7083, y_m: 1.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 33, kind: floor, x_m: 0.9917, y_m: 1.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 34, kind: floor, x_m: 1.2750, y_m: 1.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 35, kind: floor, x_m: 1.5583, y_m: 1.1000, z_m: 0.0, yaw_rad: 0.0, size_m: 0.06}
  - {id: 50, kind: wall, x_m: 0.1700, y_m: 0.0000, z_m: 0.10, yaw_rad: 1.570796, size_m: 0.06}
  - {id: 51, kind: wall, x_m: 0.5100, y_m: 0.0000, z_m: 0.10, yaw_rad: 1.570796, size_m: 0.06}
  - {id: 52, kind: wall, x_m: 0.8500, y_m: 0.0000, z_m: 0.10, yaw_rad: 1.570796, size_m: 0.06}
  - {id: 53, kind: wall, x_m: 1.1900, y_m: 0.0000, z_m: 0.10, yaw_rad: 1.570796, size_m: 0.06}
  - {id: 54, kind: wall, x_m: 1.5300, y_m: 0.0000, z_m: 0.10, yaw_rad: 1.570796, size_m: 0.06}
  - {id: 55, kind: wall, x_m: 0.1700, y_m: 1.2000, z_m: 0.10, yaw_rad: -1.570796, size_m: 0.06}
  - {id: 56, kind: wall, x_m: 0.5100, y_m: 1.2000, z_m: 0.10, yaw_rad: -1.570796, size_m: 0.06}
  - {id: 57, kind: wall, x_m: 0.8500, y_m: 1.2000, z_m: 0.10, yaw_rad: -1.570796, size_m: 0.06}
  - {id: 58, kind: wall, x_m: 1.1900, y_m: 1.2000, z_m: 0.10, yaw_rad: -1.570796, size_m: 0.06}
  - {id: 59, kind: wall, x_m: 1.5300, y_m: 1.2000, z_m: 0.10, yaw_rad: -1.570796, size_m: 0.06}
  - {id: 60, kind: wall, x_m: 0.0000, y_m: 0.2000, z_m: 0.10, yaw_rad: 0.000000, size_m: 0.06}
  - {id: 61, kind: wall, x_m: 0.0000, y_m: 0.6000, z_m: 0.10, yaw_rad: 0.000000, size_m: 0.06}
  - {id: 62, kind: wall, x_m: 0.0000, y_m: 1.0000, z_m: 0.10, yaw_rad: 0.000000, size_m: 0.06}
  - {id: 63, kind: wall, x_m: 1.7000, y_m: 0.2000, z_m: 0.10, yaw_rad: 3.141593, size_m: 0.06}
  - {id: 64, kind: wall, x_m: 1.7000, y_m: 0.6000, z_m: 0.10, yaw_rad: 3.141593, size_m: 0.06}
  - {id: 65, kind: wall, x_m: 1.7000, y_m: 1.0000, z_m: 0.10, yaw_rad: 3.141593, size_m: 0.06}
