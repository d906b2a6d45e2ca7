# The adaptive UKF: measurement noise re-estimated per input from the innovations.
extends: ../fusion.yaml
fusion: {filter: {type: aukf}}
