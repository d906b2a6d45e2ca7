# For the calibrator: the simulated robot is exactly the declared one (no undeclared
# effect); cairn-calibrate must report that nothing significant remains.
extends: ../sim.yaml
