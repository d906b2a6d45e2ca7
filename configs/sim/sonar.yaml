# A ring of eight sonars (25 degree cones, 5 m) on top of the default robot.
extends: ../sim.yaml
sonar: {enabled: true}
