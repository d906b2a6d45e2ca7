# cairn-calibrate defaults; the config directories below extend this file.
channels:
  ticks: WHEEL_TICKS
  imu: IMU
  ground_truth: GROUND_TRUTH
  wheel_source: auto          # ticks when the log has them, else the odometry poses
max_passes: 3
deskew_scans: true            # SLAM and the scan residuals on sweeps moved to their mid-sweep instant with the model's odometry
stack:
  lidar_latency_correction_s: 0.0   # cairn-lidar-driver's driver.latency_correction_s when the log was recorded
  lidar_range_scale: 1.0            # and its revolution.range_scale, range_bias_m
  lidar_range_bias_m: 0.0
calibration:
  windows:
    length_s: 2.0             # fitting windows (non-overlapping)
    eval_length_m: 2.0        # held-out error windows: this much path
    max_gap_s: 0.5
    min_motion_m: 0.05
    min_turn_rad: 0.02
    min_constraining_points: 20.0      # scans with fewer points on the direction they constrain least
    max_unconstrained_fraction: 0.3    # (a corridor) in more than this share of a window: only its heading counts
  selection:
    candidates: [wheel_radii, track_width, lidar_mount, lidar_time_offset, gyro_bias_scale, range_scale, range_bias,
                 region_slip, lidar_sweep]   # lidar_sweep: only for scans without beam times
    coupled: [[wheel_radii, track_width]]   # also tried together: alone each may hide the other
    train_fraction: 0.5
    bic_margin: 10.0          # an effect must lower BIC on the fitting part by more than this
    heldout_min_z: 2.0        # and improve the held-out windows it touches by this many standard errors (paired)
    min_heldout_improvement: 0.02   # and by this fraction of their squares
    scan_fit_min_z: 4.0       # scan-only effects: the fitting part's scan blocks improve by this many standard errors
    scan_block_s: 2.0         # blocks of scans this long (beams of a scan share their errors)
    sweep_slam_profile: true  # lidar_sweep judged with SLAM re-run on scans de-swept at 5-6 trial values (after the passes)
    slip_cell_m: 2.0          # region_slip: the box is grown from grid cells this size
    slip_min_z: 4.0           # whose fitted slip is this many standard errors from none
  scan_residuals:             # per-beam scan-to-map residuals (report, and the range bias fit)
    neighbour_radius_m: 0.15
    min_neighbours: 3
    voxel_m: 0.03
    bucket_s: 5.0             # map points from the query's 5 s bucket and the two beside it are left out
    max_residual_m: 0.3
    scan_stride: 2
    beam_stride: 2
