# cairn-localizer: AMCL on a saved map (nav2_amcl's defaults where it has them). Presets
# in configs/localizer/ extend this file. Paths are relative to the repo root.
algorithm: amcl
update_min_distance_m: 0.2
update_min_angle_deg: 11.5
beams:
  max_beams: 60
  min_range_m: 0.0
  max_range_m: 0.0
amcl:
  min_particles: 500
  max_particles: 5000
  global_particles: 50000
  kld_epsilon: 0.05
  kld_z: 2.326
  bin_xy_m: 0.5
  bin_yaw_deg: 10.0
  recovery_alpha_slow: 0.001
  recovery_alpha_fast: 0.1
  resample_interval: 1
  cluster_radius_m: 1.0
  lost_std_m: 1.0
  tracking_std_m: 0.3
  lost_min_score: 0.3
  seed: 1
  motion:                              # core/odometry_motion_model.h (GMapping's form; cairn-mapper's rbpf uses it too)
    model: differential                # or tracked (skid-steer slip shrinks the step)
    translation_per_translation: 0.3   # 2/3 of what nav2's alpha 0.2 spreads at this update gate
    translation_per_rotation: 0.2
    rotation_per_translation: 0.4
    rotation_per_rotation: 0.3
    slip_base: 0.0
    slip_per_yaw_rate: 0.0
  # The scan decides whether the odometry reported a back-up as forward motion (Freiburg 079).
  reversed_odometry: {enabled: true, min_score_gain: 0.02, particles_scored: 100}
  sensor:
    model: likelihood_field
    likelihood_field: {sigma_hit_m: 0.2, z_hit: 0.95, z_rand: 0.05, max_distance_m: 2.0, random_range_m: 12.0}
    beam: {sigma_hit_m: 0.2, lambda_short: 0.1, z_hit: 0.5, z_short: 0.05, z_max: 0.05, z_rand: 0.5}
scan_to_map:
  use_real_time_matcher: true
  real_time: {linear_search_window_m: 0.2, angular_search_window_deg: 10.0, translation_delta_cost_weight: 0.1, rotation_delta_cost_weight: 0.1}
  ceres: {occupied_space_weight: 1.0, translation_weight: 10.0, rotation_weight: 40.0, max_num_iterations: 20}
  relocalization: {linear_search_window_m: 3.0, angular_search_window_deg: 180.0, branch_and_bound_depth: 6}
  global_branch_and_bound_depth: 7
  voxel_filter: {max_length_m: 0.5, min_num_points: 200, max_range_m: 50.0}
  min_score: 0.4
  lost_after_poor_matches: 5
  relocalization_min_score: 0.5
  relocalize_every_n_scans: 10
  min_sigma_xy_m: 0.01
  min_sigma_yaw_rad: 0.005
process:
  map_file: ""
  map_channel: MAP        # the loaded map for the dashboard: at start, then every map_period_s ("" = not sent)
  map_period_s: 5.0
  scan_channel: LIDAR_SCAN
  odometry_channel: ODOM_WHEEL
  odometry_type: wheel_odometry_t
  initial_pose_channel: INITIAL_POSE
  pose_channel: POSE_LOCALIZED
  correction_channel: TF_MAP_ODOM
  status_channel: LOCALIZATION_STATUS
  lidar_mount_xyyaw: [0.0, 0.0, 0.0]
  start: global
  initial_pose_xyyaw: [0.0, 0.0, 0.0]
  initial_sigma_xyyaw: [0.5, 0.5, 0.26]
  max_odometry_gap_s: 0.5
