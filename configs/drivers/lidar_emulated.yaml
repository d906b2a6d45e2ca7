# cairn-lidar-driver against cairn-device-emulator: its pty, its mount convention, and
# the revolution of delay with which the emulator writes a simulated sweep.
extends: lidar.yaml
driver:
  serial: {device: /tmp/cairn-devices/lidar}
  latency_correction_s: 0.1
session: {motor_spinup_s: 0.0}
revolution: {upside_down: true, angle_offset_deg: 180.0}
