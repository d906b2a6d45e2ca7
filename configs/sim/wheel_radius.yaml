# The right wheel is 1% larger than declared: odometry curves left.
extends: ../sim.yaml
effects: {wheel_radius_scale_right: 1.01}
