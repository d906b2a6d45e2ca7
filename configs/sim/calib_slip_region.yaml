# For the calibrator: a wet floor around the south-east corner of the corridor loop
# (the last 6 m of the south corridor and the east corridor up to y = 10) where the base
# covers 75 % of the wheel travel, on a route that drives up the east corridor, turns
# round at the door (y = 13) and comes back: the fitting (first) and held-out (second)
# halves of a 2-minute log both cross the whole wet floor.
extends: ../sim.yaml
route:
  waypoints_xy_m: [[5, 5], [25, 5], [25, 13], [25, 5]]
  closed: true
  laps: 3
effects:
  slip_regions: [{name: wet_floor, box_xyxy_m: [19, 4, 26, 10], slip_ratio: 0.25}]
