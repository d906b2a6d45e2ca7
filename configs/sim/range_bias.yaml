# Ranges read 2% long plus 3 cm.
extends: ../sim.yaml
effects: {range_scale: 1.02, range_bias_m: 0.03}
