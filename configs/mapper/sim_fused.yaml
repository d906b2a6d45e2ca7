# cairn-mapper in the default deployment: fusion's ODOM_ESTIMATE (adaptive UKF over the
# wheels and the gyro) as the motion prior, and LIDAR_SCAN de-skewed with it. On
# bench/seed002 (wheel slip, IMU noise, motion distortion) this lowers the mean position
# error against wheel odometry without de-skew; SCAN_FILTERED as the input (the
# feature extractor's grazing-incidence filter) loses the featureless corridor there.
extends: sim.yaml
process: {odometry_channel: ODOM_ESTIMATE, odometry_type: odometry_estimate_t}
