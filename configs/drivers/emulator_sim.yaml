# The world behind cairn-device-emulator: the default simulated robot with GPS on.
extends: ../sim.yaml
gps: {enabled: true}
