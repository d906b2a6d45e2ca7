# For the calibrator: the right wheel is 0.6% larger and the left 0.2% smaller than declared.
extends: ../sim.yaml
effects: {wheel_radius_scale_left: 0.998, wheel_radius_scale_right: 1.006}
