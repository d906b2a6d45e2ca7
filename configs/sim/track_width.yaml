# The effective track width is 5% wider than declared: odometry over-turns.
extends: ../sim.yaml
effects: {track_width_scale: 1.05}
