# For the planner end-to-end test: no scripted route, so the robot obeys CMD_VEL only,
# and an ideal lidar and odometry (no noise, dropouts or distortion), so that the
# planner's odom-frame pose is the true pose shifted by the start.
extends: ../sim.yaml
route: {waypoints_xy_m: []}
lidar: {range_noise_m: 0.0, dropout_probability: 0.0}
effects: {motion_distortion: false}
