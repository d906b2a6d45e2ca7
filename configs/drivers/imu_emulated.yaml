extends: imu.yaml
driver:
  serial: {device: /tmp/cairn-devices/imu}
