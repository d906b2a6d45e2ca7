# cairn-dashboard in a deployment with cairn-cmd-mux (configs/cmd_mux.yaml): teleop goes to
# the mux's teleop input, which overrides the planner and hands back after its timeout.
extends: ../dashboard.yaml
teleop: {channel: CMD_VEL_TELEOP}
