# A slippery floor in the east corridor: 25% of the wheel travel is lost there.
extends: ../sim.yaml
effects:
  slip_regions: [{name: wet_floor, box_xyxy_m: [26, 12, 38, 14], slip_ratio: 0.25}]
