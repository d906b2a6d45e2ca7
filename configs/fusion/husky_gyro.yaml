# configs/fusion/husky.yaml without the IMU's absolute yaw: wheel twist (vx, vy, yaw
# rate) and the gyro's yaw rate (no accelerations: a lateral bias of 0.03 m/s^2 reads
# as a turn through ay = vx * yaw rate), so the heading is dead-reckoned and
# the gyro bias is observed against the wheels. The bench shows which of the two
# follows the GPS track better.
extends: husky.yaml
fusion:
  odom:
    fuse: [false, false, false, true, true, true, false, false]
  imu:
    fuse: [false, false, false, false, false, true, false, false]
