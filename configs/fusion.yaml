# cairn-fusion: wheel odometry + IMU gyro into a smooth pose in the odom frame, for the
# simulated differential robot (configs/sim.yaml). Variants in configs/fusion/ extend
# this file and name only what they change.
#
# Vectors of eight under inputs follow the observables x, y, yaw, vx, vy, yaw_rate, ax, ay
# (ay is the centripetal acceleration vx * yaw_rate). Vectors of eight under filter
# follow the state x, y, yaw, vx, vy, yaw_rate, ax, gyro_bias.
publish_rate_hz: 50.0
frame_id: odom
child_frame_id: base_link
channels:
  odom: ODOM_WHEEL
  imu: IMU
  gps: GPS
  pose: POSE_CORRECTION          # later: SLAM poses as corrections
  tf_static: TF_STATIC           # static_transform_t: an IMU mount's yaw (child frame = the IMU's frame_id)
  pose_out: POSE_ODOM            # pose2_stamped_t
  estimate_out: ODOM_ESTIMATE    # odometry_estimate_t: pose, twist, full covariance
  status_out: FUSION_STATUS      # fusion_status_t: per-input counts and mean NIS
imu:
  remove_gravity: true           # only possible when the IMU gives its orientation
  gravity_mps2: 9.80665
  mount_rpy_rad: [0.0, 0.0, 0.0]   # R_base_imu = Rz(yaw) Ry(pitch) Rx(roll)
  mount_yaw_from_tf_static: true   # a TF_STATIC for the IMU's frame replaces the yaw above
  gyro_bias_radps: 0.0             # the gyro reads gyro_scale * yaw rate + bias (cairn-calibrate's gyro_bias_scale)
  gyro_scale: 1.0
gps:
  datum_from_first_fix: true     # else the datum below
  datum_latitude_deg: 0.0
  datum_longitude_deg: 0.0
  datum_altitude_m: 0.0
  enu_yaw_in_odom_rad: 0.0
  datum_average_fixes: 10        # first fix: the ENU origin; these first fixes: where it is in odom
fusion:
  filter:
    type: ekf                    # ekf | ukf | aukf
    process_noise_density: [1.0e-6, 1.0e-6, 1.0e-6, 0.05, 0.001, 0.001, 0.1, 1.0e-8]
    initial_state: [0, 0, 0, 0, 0, 0, 0, 0]
    initial_variance: [1.0e-6, 1.0e-6, 1.0e-6, 1.0, 1.0, 1.0, 1.0, 1.0e-4]
    sigma_points: {alpha: 1.0, beta: 2.0, kappa: 0.0}
    adaptive:                    # aukf only: Sage-Husa with forgetting factor b
      forgetting_factor: 0.98
      adapt_process_noise: false
      adapt_measurement_noise: true
      min_ratio: 0.1
      max_ratio: 1000.0
  history_s: 0.5
  max_gap_s: 2.0
  clock_jump_reset_s: 10.0
  odom:
    enabled: true
    fuse: [false, false, false, true, true, true, false, false]
    use_message_covariance: true
    variances: [1, 1, 1, 1.0e-4, 1.0e-4, 4.0e-4, 1, 1]
    mahalanobis_threshold: 0.0
    max_delay_s: 0.2
  imu:
    enabled: true
    fuse: [false, false, false, false, false, true, false, false]
    use_message_covariance: true
    variances: [1, 1, 0.01, 1, 1, 1.0e-5, 0.04, 0.04]
    mahalanobis_threshold: 0.0
    max_delay_s: 0.2
  gps:
    enabled: false
    fuse: [true, true, false, false, false, false, false, false]
    use_message_covariance: true
    variances: [4.0, 4.0, 1, 1, 1, 1, 1, 1]
    mahalanobis_threshold: 5.0
    max_delay_s: 0.5
  pose:
    enabled: true
    fuse: [true, true, true, false, false, false, false, false]
    use_message_covariance: true
    variances: [0.01, 0.01, 0.001, 1, 1, 1, 1, 1]
    mahalanobis_threshold: 5.0
    max_delay_s: 0.5
