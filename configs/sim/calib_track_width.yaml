# For the calibrator: the effective track width is 4% wider than declared.
extends: ../sim.yaml
effects: {track_width_scale: 1.04}
