# cairn-mapper in the default deployment: fusion's ODOM_ESTIMATE (adaptive UKF over the
# wheels and the gyro) as the motion prior, and LIDAR_SCAN de-skewed with it. On
# bench/seed002 (wheel slip, IMU noise, motion distortion) this lowers the mean position
# error against wheel odometry without de-skew; SCAN_FILTERED as the input (the
# feature extractor's grazing-incidence filter) loses the featureless corridor there.
extends: sim.yaml
process: {odometry_channel: ODOM_ESTIMATE, odometry_type: odometry_estimate_t}
# process.imu_yaw_prior stays off: on bench/seed002's logs (seeds 4-6, 0.2-0.5 m/s, never tuned
# on) the gyro's rotation over fusion's raised the ATE rmse in 8 of 11 runs (mean 0.0130 ->
# 0.0164 m); fusion already weighs the gyro against the wheels.
