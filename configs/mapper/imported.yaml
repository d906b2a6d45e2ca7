# cairn-mapper on any log cairn-import wrote (ROS bags, CARMEN logs, the Kuemmerle benchmark,
# MIT Killian, the Freiburg hospital): graph SLAM with configs/mapper.yaml's defaults, and the
# lidar mount from the log's TF_STATIC (lidar_mount_xyyaw: []), so no log needs its own config.
#   cairn-mapper --config configs/mapper/imported.yaml --offline IN.lcmlog -o OUT.lcmlog
extends: ../mapper.yaml
process:
  scan_channel: LIDAR_SCAN
  odometry_channel: ODOM_WHEEL
  odometry_type: wheel_odometry_t
  # [] : from TF_STATIC (base_link -> the scans' frame, or its only base_link child); none there:
  # scans dropped and counted, and an offline run fails. [x, y, yaw] overrides TF_STATIC (a
  # TF_STATIC that disagrees is warned about; processes/mapper/lidar_mount.h).
  lidar_mount_xyyaw: []
  tf_static_channel: TF_STATIC
  map_period_s: 2.0                # live: MAP every this many seconds of wall time
  # Offline, MAP and TRAJECTORY (each grows with the map) go into the output log at most every
  # this many seconds of log time, the final ones always: the output log stays within a few
  # times the input (MIT Killian: see bench/mapping_scale).
  offline_output_period_s: 60.0
  map_resolution_m: 0.05
  trajectory_period_s: 2.0
  background_when_offline: false
  odometry_wait_s: 0.5
  deskew: {enabled: true, max_extrapolation_s: 0.05}   # sweeps without beam timing (imported logs) pass as recorded
  # The IMU's yaw rate (imu_t on channel, z axis up) as the rotation of each odometry step, the
  # translation staying the odometry's (processes/mapper/imu_yaw_prior.h). gyro_bias_radps and
  # gyro_scale: the gyro's calibration, as fusion's imu section.
  imu_yaw_prior: {enabled: false, channel: IMU, max_gap_s: 0.05, gyro_bias_radps: 0.0, gyro_scale: 1.0}
