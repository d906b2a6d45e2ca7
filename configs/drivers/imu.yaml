# cairn-imu-driver on the robot: a WitMotion WT901 (standard protocol) at 115200 baud,
# 200 Hz output of acceleration, angular rate and angle.
driver:
  serial: {device: /dev/ttyUSB1, baud_rate: 115200, reconnect_initial_s: 0.1, reconnect_max_s: 2.0, no_data_timeout_s: 1.0}
  latency_correction_s: 0.0
  poll_period_s: 0.002
channel: IMU
frame_id: imu
gyro_noise_radps: 0.002
accel_noise_mps2: 0.02
orientation_noise_rad: 0.01
