# The unscented Kalman filter on the default inputs.
extends: ../fusion.yaml
fusion: {filter: {type: ukf}}
