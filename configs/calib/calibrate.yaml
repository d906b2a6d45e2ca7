# cairn-calibrate defaults; the config directories below extend this file.
channels:
  ticks: WHEEL_TICKS
  imu: IMU
  ground_truth: GROUND_TRUTH
  wheel_source: auto          # ticks when the log has them, else the odometry poses
max_passes: 3
calibration:
  windows:
    length_s: 2.0             # fitting windows (non-overlapping)
    eval_length_m: 2.0        # held-out error windows: this much path
    max_gap_s: 0.5
    min_motion_m: 0.05
    min_turn_rad: 0.02
  selection:
    candidates: [wheel_radii, track_width, lidar_mount, lidar_time_offset, gyro_bias_scale]
    train_fraction: 0.5
    bic_margin: 10.0
    min_heldout_improvement: 0.05
