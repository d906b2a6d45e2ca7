# cairn-mapper on the Kuemmerle benchmark's intel log: SICK LMS at the base origin (tf_static is the identity).
extends: sim.yaml
local_slam: {max_range_m: 30.0}
process: {lidar_mount_xyyaw: [0.0, 0.0, 0.0]}
