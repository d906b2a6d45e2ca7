# Several undeclared effects at once, for the calibrator.
extends: ../sim.yaml
effects:
  wheel_radius_scale_right: 1.01
  track_width_scale: 1.04
  lidar_mount_offset_xyyaw: [0.0, 0.0, 0.0349066]
  lidar_latency_s: 0.03
  gyro_bias_radps: 0.005
  slip_regions: [{name: wet_floor, box_xyxy_m: [26, 12, 38, 14], slip_ratio: 0.2}]
