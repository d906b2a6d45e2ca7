# configs/fusion/husky.yaml with only the IMU mount's roll: the yaw (-90 deg) must come
# from a TF_STATIC base_link -> imu_link message (tests/fusion/husky_test.cpp adds one).
extends: ../../configs/fusion/husky.yaml
imu:
  mount_rpy_rad: [1.570796327, 0.0, 0.0]
  mount_yaw_from_tf_static: true
