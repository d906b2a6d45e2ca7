# cairn-planner on a saved map (configs/procman/sim_localize.yaml): the map from a file,
# the pose from cairn-localizer in that map's frame, unknown space lethal (the map is
# finished), and its commands to cairn-cmd-mux (configs/cmd_mux.yaml).
extends: ../planner.yaml
map_file: logs/sim_world.yaml
channels: {pose: POSE_LOCALIZED, cmd_vel: CMD_VEL_NAV}
