# For the calibrator: a slippery floor along the east corridor (the route's y = 13 m leg
# from x = 25 to 37 m) where the base covers 75% of the wheel travel.
extends: ../sim.yaml
effects:
  slip_regions: [{name: wet_floor, box_xyxy_m: [26, 12, 38, 14], slip_ratio: 0.25}]
