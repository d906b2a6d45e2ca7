# cairn-mapper's particle filter on cairn-sim: the RPLIDAR A2 preset (12 m), 0.1 m ahead of the base.
extends: rbpf.yaml
rbpf:
  filter: {max_usable_range_m: 12.0}
  update: {linear_update_m: 0.5, angular_update_rad: 0.25, temporal_update_s: 5.0}
process: {lidar_mount_xyyaw: [0.1, 0.0, 0.0]}
