# For the calibrator: the gyro reads 2% high with a constant 0.008 rad/s bias.
extends: ../sim.yaml
effects: {gyro_bias_radps: 0.008, gyro_scale: 1.02}
