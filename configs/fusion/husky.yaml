# The Clearpath Husky of robot_localization's test1.bag (imported by cairn-import):
# as in its EKF/UKF regression tests, wheel twist vx, vy and the IMU's absolute yaw,
# yaw rate and accelerations (gravity removed). GPS stays out: it is the reference.
extends: ../fusion.yaml
# The bag has no tf: robot_localization's test publishes base_link -> imu_link as
# static_transform_publisher 0 -0.3 0.52 -1.570796327 0 1.570796327 (yaw pitch roll).
imu:
  mount_rpy_rad: [1.570796327, 0.0, -1.570796327]
fusion:
  filter:
    initial_variance: [1.0e-6, 1.0e-6, 10.0, 1.0, 1.0, 1.0, 1.0, 1.0e-4]
  odom:
    fuse: [false, false, false, true, true, false, false, false]
  imu:
    fuse: [false, false, true, false, false, true, true, true]
