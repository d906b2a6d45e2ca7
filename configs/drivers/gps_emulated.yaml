extends: gps.yaml
driver:
  serial: {device: /tmp/cairn-devices/gps, baud_rate: 115200}
