# cairn-feature-extractor on cairn-sim (RPLIDAR A2 preset, 12 m, mounted 0.1 m ahead of the base).
process:
  scan_channel: LIDAR_SCAN
  odometry_channel: ODOM_WHEEL
  filtered_channel: SCAN_FILTERED
  features_channel: SCAN_FEATURES
  lidar_mount_xyyaw: [0.1, 0.0, 0.0]
  odometry_wait_s: 0.5
preprocessing:
  range: {min_range_m: 0.15, max_range_m: 12.0}
  isolated: {enabled: true, window: 2, min_neighbours: 2, gap_m: 0.05, gap_ratio: 6.0}  # sunlight, dust: returns with no surface around them
  occlusion: {enabled: true, depth_jump_m: 0.3, depth_jump_ratio: 0.1, neighbours: 3}
  parallel: {enabled: true, min_incidence_deg: 10.0}
  deskew: {enabled: true, max_extrapolation_s: 0.05}
  curvature: {half_window: 3}
  features:
    sectors: 6
    max_corners_per_sector: 20
    max_flat_per_sector: 0
    corner_threshold: 0.25
    flat_threshold: 0.05
    suppression_beams: 3
  voxel: {enabled: false, leaf_size_m: 0.1}
