# cairn-mapper on cairn-sim: the RPLIDAR A2 preset (12 m), mounted 0.1 m ahead of the base.
extends: ../mapper.yaml
# A node every 0.1 m instead of configs/mapper.yaml's (Cartographer's) 0.2 m: each scan is matched
# against a submap whose newest insertion is one node back, and where the scan constrains the
# motion along the corridor only weakly (structure coming into view through a doorway), local
# SLAM pulls the scan back toward that insertion by up to the distance since it; on
# bench/seed002 (seeds 1-6) this was the largest offset of most runs, 5-10 cm for 1-3 scans
# at 0.2 m, gone at 0.1 m (bench/seed002/README.md).
local_slam: {max_range_m: 12.0, motion_filter: {max_distance_m: 0.1}}
process:
  scan_channel: LIDAR_SCAN
  odometry_channel: ODOM_WHEEL
  odometry_type: wheel_odometry_t   # or fusion's odometry_estimate_t (ODOM_ESTIMATE), pose2_stamped_t (POSE_ODOM)
  lidar_mount_xyyaw: [0.1, 0.0, 0.0]
  tf_static_channel: TF_STATIC     # lidar_mount_xyyaw [] takes the mount from there
  map_period_s: 2.0
  offline_output_period_s: 60.0    # offline: MAP and TRAJECTORY at most this often in log time (the final ones always)
  map_resolution_m: 0.05
  trajectory_period_s: 2.0
  background_when_offline: false
  odometry_wait_s: 0.5      # scans wait for the odometry that covers their stamp
  # Sweeps with per-beam time offsets (cairn-sim's LIDAR_SCAN) are de-skewed to their stamp with
  # the odometry (libs/sensors deskewScan); sweeps without (imported logs, SCAN_FILTERED) pass as they are.
  deskew: {enabled: true, max_extrapolation_s: 0.05}
  # The IMU's yaw rate (imu_t on channel, z axis up) as the rotation of each odometry step, the
  # translation staying the odometry's (processes/mapper/imu_yaw_prior.h). gyro_bias_radps and
  # gyro_scale: the gyro's calibration, as fusion's imu section.
  imu_yaw_prior: {enabled: false, channel: IMU, max_gap_s: 0.05, gyro_bias_radps: 0.0, gyro_scale: 1.0}
# The robot drives the same rooms for hours: finished submaps covered by newer ones leave the
# graph (configs/mapper.yaml's overlapping_submaps_trimmer), so the mapper's memory follows
# the area mapped. bench/mapper_memory: RSS and ATE with it on and off on 30 min of the route.
pose_graph: {overlapping_submaps_trimmer: {enabled: true}}
