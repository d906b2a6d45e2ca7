# cairn-gps-driver on the robot: a u-blox receiver's NMEA output at 9600 baud.
driver:
  serial: {device: /dev/ttyACM1, baud_rate: 9600, reconnect_initial_s: 0.2, reconnect_max_s: 5.0, no_data_timeout_s: 3.0}
  latency_correction_s: 0.0
  poll_period_s: 0.005
channel: GPS
frame_id: gps
uere_m: 3.0
