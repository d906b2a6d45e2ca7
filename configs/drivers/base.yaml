# cairn-base-driver on the robot: the motor controller on /dev/ttyACM0 speaking
# libs/drivers/BASE_PROTOCOL.md. The odometry parameters are the declared ones of the
# robot (configs/sim.yaml's robot); the PWM map is the motor calibration.
driver:
  serial: {device: /dev/ttyACM0, baud_rate: 115200, reconnect_initial_s: 0.1, reconnect_max_s: 2.0, no_data_timeout_s: 1.0}
  latency_correction_s: 0.0
  poll_period_s: 0.002
odometry: {wheel_radius_left_m: 0.077, wheel_radius_right_m: 0.077, track_width_m: 0.33, ticks_per_revolution: 2000}
pwm_map: {deadband: 40, speed_at_full_mps: 1.2}
cmd_timeout_s: 0.5
command_period_s: 0.05
device_watchdog_ms: 300
cmd_channel: CMD_VEL
ticks_channel: WHEEL_TICKS
odometry_channel: ODOM_WHEEL
