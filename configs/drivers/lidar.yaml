# cairn-lidar-driver on the robot: an RPLIDAR A2M8 on its USB adapter (A3: 256000 baud,
# scan_mode express). Stamps are the host reception time minus latency_correction_s.
driver:
  serial: {device: /dev/ttyUSB0, baud_rate: 115200, reconnect_initial_s: 0.1, reconnect_max_s: 2.0, no_data_timeout_s: 2.0}
  latency_correction_s: 0.0
  poll_period_s: 0.002
session:
  scan_mode: express
  motor_pwm: 660
  motor_spinup_s: 1.0
  response_timeout_s: 1.0
  scan_timeout_s: 1.0
revolution:
  upside_down: false
  angle_offset_deg: 0.0
  range_min_m: 0.15
  range_max_m: 12.0
  min_beams: 100
  range_scale: 1.0     # the device reads range_scale * range + range_bias_m (cairn-calibrate's range effects)
  range_bias_m: 0.0
channel: LIDAR_SCAN
frame_id: laser
