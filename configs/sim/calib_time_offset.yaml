# For the calibrator: lidar stamps lag the capture by 30 ms; odometry and IMU stamps are on
# time. The sweep is captured at once: cairn-mapper does not de-skew sweeps, and with a
# sweeping lidar its pose sits about 20 ms after mid-sweep, which the calibrator would read
# as part of the offset (0.024 s instead of 0.030 s with distortion on).
extends: ../sim.yaml
effects: {lidar_latency_s: 0.03, motion_distortion: false}
