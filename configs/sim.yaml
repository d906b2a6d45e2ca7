# cairn-sim: the default world, a differential robot with an RPLIDAR A2, and no
# effects: the simulated robot is exactly the declared one. Presets in configs/sim/
# extend this file and name only what they change. Paths are relative to the repo root.
seed: 1
physics_rate_hz: 1000.0
encoder_rate_hz: 50.0
ground_truth_rate_hz: 50.0
cmd_timeout_s: 0.5
initial_pose_xyyaw: [5.0, 5.0, 0.0]
world:
  segments_file: configs/worlds/default.world
  map_yaml: ""
robot:
  model: differential
  wheel_radius_m: 0.077
  track_width_m: 0.33
  ticks_per_revolution: 2000
  footprint_radius_m: 0.2
  max_speed_mps: 1.0
  max_yaw_rate_radps: 2.0
  max_accel_mps2: 1.0
  max_yaw_accel_radps2: 4.0
  tracked:
    pwm_gain_mps: 0.0032
    pwm_offset_mps: -0.4045
    max_pwm: 255.0
    slip_base: 0.02
    slip_per_yaw_rate: 0.05
    icr_expansion: 1.3
lidar:
  model: rplidar_a2
  custom: {fov_deg: 360.0, num_beams: 360, rate_hz: 10.0, range_min_m: 0.15, range_max_m: 12.0}
  range_noise_m: 0.01
  dropout_probability: 0.01
  sunlight_probability: 0.0
  sunlight_bursts: {bursts_per_minute: 0.0, duration_s: 2.0, width_deg: 20.0, beam_probability: 0.5}  # configs/sim/sunlight.yaml
  mount_xyyaw: [0.1, 0.0, 0.0]
imu:
  enabled: true
  rate_hz: 200.0
  gyro_noise_radps: 0.002
  accel_noise_mps2: 0.02
gps:
  enabled: false
  rate_hz: 2.5
  noise_m: 1.0
  datum_latitude_deg: 48.8566
  datum_longitude_deg: 2.3522
  datum_altitude_m: 35.0
  outages_s: []
sonar:
  enabled: false
  rate_hz: 10.0
  count: 8
  ring_radius_m: 0.2
  fov_deg: 25.0
  range_min_m: 0.05
  range_max_m: 5.0
  noise_m: 0.01
  rays_per_cone: 5
route:
  # The corridor loop, out along the featureless corridor, up into the hall and back.
  waypoints_xy_m: [[5, 5], [25, 5], [25, 13], [37, 13], [33, 13], [33, 22], [33, 13], [25, 13], [25, 21], [5, 21]]
  closed: true
  laps: 3
  speed_mps: 0.5
  lookahead_m: 0.6
  max_yaw_rate_radps: 1.0
effects:
  wheel_radius_scale_left: 1.0
  wheel_radius_scale_right: 1.0
  track_width_scale: 1.0
  pwm_gain_scale: 1.0
  slip_regions: []
  lidar_mount_offset_xyyaw: [0.0, 0.0, 0.0]
  motion_distortion: true
  unstamped_sweep_s: 0.0   # > 0: beams captured over this many seconds, the scan published without beam times
  range_scale: 1.0
  range_bias_m: 0.0
  lidar_latency_s: 0.0
  odom_latency_s: 0.0
  imu_latency_s: 0.0
  gyro_scale: 1.0
  gyro_bias_radps: 0.0
  gyro_bias_walk_radps_per_sqrt_s: 0.0
  accel_bias_mps2: 0.0
people: []   # walking by: {path_xy_m: [[x, y], ...], speed_mps, radius_m, start_s}, as in configs/sim/people.yaml
