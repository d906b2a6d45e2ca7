# For bench/fusion: wheel slip that the stack's odometry does not model, on two floors
# the route crosses three times: the wet east corridor (30% of wheel travel lost) and a
# gravel strip on the north corridor (15%). The bench adds a period of IMU vibration on
# top, which the simulator has no effect for yet.
extends: ../sim.yaml
effects:
  slip_regions:
    - {name: wet_floor, box_xyxy_m: [26, 12, 38, 14], slip_ratio: 0.3}
    - {name: gravel, box_xyxy_m: [8, 20, 20, 22], slip_ratio: 0.15}
