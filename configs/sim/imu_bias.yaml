# The gyro has a 0.01 rad/s bias that walks, and a 1% scale error.
extends: ../sim.yaml
effects: {gyro_bias_radps: 0.01, gyro_bias_walk_radps_per_sqrt_s: 0.0005, gyro_scale: 1.01}
