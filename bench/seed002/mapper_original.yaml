# The original pipeline: raw LIDAR_SCAN (no de-skew) and wheel odometry as the motion prior.
extends: ../../configs/mapper/sim.yaml
process: {deskew: {enabled: false}}
