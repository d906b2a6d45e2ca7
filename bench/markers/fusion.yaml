# bench-markers-fusion: the planar marker poses with and without wheel odometry at every
# odometry step (50 Hz; camera 10 Hz; each marker pose 2 steps = 40 ms after its image).
# "held-out" is bench.yaml's held-out loop (same patch, 300 frames, same seed and unseen
# image effects); "+ blind" covers the camera for 2 s of every 5; "field loop" is the
# figure-eight of configs/markers/camera_sim.yaml over the middle of the field, blind likewise.
# The odometry errors are those of configs/markers/camera_sim.yaml.
setup_file: ../../configs/markers/setup.yaml
rate_hz: 10.0
odometry_per_frame: 5
latency_steps: 2
odometry: {scale_error: 0.02, yaw_drift_rad_per_m: 0.05, sigma_xy_per_sqrt_m: 0.01, sigma_yaw_per_sqrt_m: 0.01,
           sigma_yaw_per_sqrt_rad: 0.01}
odometry_seed: 1
analytical:
  method: planar
  max_viewing_angle_deg: 70.0
  max_joint_viewing_angle_deg: 85.0
  min_side_px: 12.0
  max_marker_reprojection_px: 3.0
  outlier_distance_m: 0.05
  outlier_yaw_deg: 10.0
  max_height_error_m: 0.03
  max_tilt_deg: 10.0
  corner_sigma_px: 0.5
  planar_iterations: 15
gate: {max_speed_mps: 1.0, max_turn_rate_radps: 4.0, margin_m: 0.05, margin_rad: 0.2, reacquire_after: 3}
filter:
  sigma_xy_per_sqrt_m: 0.02
  sigma_yaw_per_sqrt_m: 0.02
  sigma_yaw_per_sqrt_rad: 0.03
  min_marker_sigma_xy_m: 0.002
  min_marker_sigma_yaw_rad: 0.004
  gate_chi2: 16.27
  agree_before_reset: 3
  agree_distance_m: 0.05
  agree_yaw_rad: 0.1
scenarios:
  - name: held-out
    region: {x_min_m: 0.60, x_max_m: 0.65, y_min_m: 0.50, y_max_m: 0.55, step_m: 0.01, headings_rad: [0.0]}
    frames: 300
    effects:
      {gain: 0.8, gain_jitter: 0.3, offset: 20.0, gamma: 1.3, blur_sigma_px: 0.8, motion_blur_px: 3.0,
       noise_sigma: 6.0, salt_pepper_fraction: 0.002, occluders: 1, occluder_radius_px: 15.0}
    seed: 7778
    blind_period_s: 0.0
    blind_s: 0.0
  - name: held-out + blind
    region: {x_min_m: 0.60, x_max_m: 0.65, y_min_m: 0.50, y_max_m: 0.55, step_m: 0.01, headings_rad: [0.0]}
    frames: 300
    effects:
      {gain: 0.8, gain_jitter: 0.3, offset: 20.0, gamma: 1.3, blur_sigma_px: 0.8, motion_blur_px: 3.0,
       noise_sigma: 6.0, salt_pepper_fraction: 0.002, occluders: 1, occluder_radius_px: 15.0}
    seed: 7778
    blind_period_s: 5.0
    blind_s: 2.0
  - name: field loop + blind
    region: {x_min_m: 0.3, x_max_m: 1.4, y_min_m: 0.3, y_max_m: 0.9, step_m: 0.01, headings_rad: [0.0]}
    frames: 300
    effects:
      {gain: 0.8, gain_jitter: 0.3, offset: 20.0, gamma: 1.3, blur_sigma_px: 0.8, motion_blur_px: 3.0,
       noise_sigma: 6.0, salt_pepper_fraction: 0.002, occluders: 1, occluder_radius_px: 15.0}
    seed: 7778
    blind_period_s: 5.0
    blind_s: 2.0
