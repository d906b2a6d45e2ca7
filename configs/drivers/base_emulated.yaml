extends: base.yaml
driver:
  serial: {device: /tmp/cairn-devices/base}
