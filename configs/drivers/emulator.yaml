# cairn-device-emulator: RPLIDAR A2, motor base, WitMotion IMU and NMEA GPS on ptys at
# /tmp/cairn-devices/<device>, fed by configs/drivers/emulator_sim.yaml in real time.
# The *_emulated.yaml driver configs point at these links.
sim_config: configs/drivers/emulator_sim.yaml
link_dir: /tmp/cairn-devices
devices: [lidar, base, imu, gps]
unplug_s: 1.0
faults: {garbage_probability: 0.0, bit_flip_probability: 0.0, seed: 1}
lidar: {upside_down: true, angle_offset_deg: 180.0, model: 40}
base:
  pwm_map: {deadband: 40, speed_at_full_mps: 1.2}
  idle: route
gps: {talker: GN, quality: 1, satellites: 9, uere_m: 3.0}
