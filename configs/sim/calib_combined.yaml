# For the calibrator: several undeclared effects at once (sweep captured at once, as in
# calib_time_offset.yaml).
extends: ../sim.yaml
effects:
  wheel_radius_scale_right: 1.005
  track_width_scale: 1.03
  lidar_mount_offset_xyyaw: [0.0, 0.0, 0.0174533]
  lidar_latency_s: 0.02
  gyro_bias_radps: 0.005
  motion_distortion: false
