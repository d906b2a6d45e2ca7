# cairn-camera-sim with the camera blind for 2 s of every 5 (lens covered): the markers
# are out of view for 20 frames at a time while the odometry goes on.
extends: camera_sim.yaml
blind_period_s: 5.0
blind_s: 2.0
