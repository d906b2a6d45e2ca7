# The default world and robot with no scripted route: the robot drives on CMD_VEL only
# (the planner's, or teleop from the dashboard). Used by the default deployment.
extends: ../sim.yaml
route: {waypoints_xy_m: []}
sonar: {enabled: true}   # the ring of eight the planner uses as the lidar's backup
