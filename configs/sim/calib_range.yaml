# For the calibrator: the lidar's ranges read 2% long plus 3 cm (sensor calibration
# error); the wheels and everything else are as declared.
extends: ../sim.yaml
effects: {range_scale: 1.02, range_bias_m: 0.03}
