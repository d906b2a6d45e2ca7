# The improved pipeline: fusion's adaptive-UKF ODOM_ESTIMATE (wheels + gyro) as the motion
# prior, and the mapper's own de-skew of LIDAR_SCAN's timed beams with it.
extends: ../../configs/mapper/sim.yaml
process: {odometry_channel: ODOM_ESTIMATE, odometry_type: odometry_estimate_t}
