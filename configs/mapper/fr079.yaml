# cairn-mapper on the Kuemmerle benchmark's fr079 log: SICK LMS 4 cm ahead of the base (tf_static).
extends: sim.yaml
local_slam: {max_range_m: 30.0}
process: {lidar_mount_xyyaw: [0.04, 0.0, 0.0]}
