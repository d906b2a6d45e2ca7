# cairn-mapper on the Mines log (cairn-import exp1.dat): a Hokuyo URG-04LX (4 m) 145 mm
# ahead of the axle; the odometry is what cairn-calibrate integrates from WHEEL_TICKS.
extends: ../../mapper/sim.yaml
local_slam: {max_range_m: 4.0}
process: {lidar_mount_xyyaw: [0.145, 0.0, 0.0]}
