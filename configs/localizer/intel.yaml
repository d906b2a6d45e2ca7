# cairn-localizer on the Kuemmerle benchmark's intel log (SICK LMS at the base origin) with a
# map cairn-mapper made of the log's first half (bench/localization/real_data.sh sets map_file).
extends: ../localizer.yaml
beams: {max_beams: 60, min_range_m: 0.0, max_range_m: 30.0}
amcl:
  sensor:
    likelihood_field: {sigma_hit_m: 0.2, z_hit: 0.95, z_rand: 0.05, max_distance_m: 2.0, random_range_m: 30.0}
process:
  map_file: ""
  lidar_mount_xyyaw: [0.0, 0.0, 0.0]
  start: pose
