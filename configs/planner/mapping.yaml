# cairn-planner while the map is being built (the default deployment): space the mapper
# has not seen yet is plannable, obstacles come from the map and the live scan. On a
# finished map keep configs/planner.yaml's unknown_policy: lethal.
extends: ../planner.yaml
navigator:
  costmap: {unknown_policy: free}
# The default deployment arbitrates the planner with teleop (configs/cmd_mux.yaml).
channels: {cmd_vel: CMD_VEL_NAV}
