# cairn-localizer in configs/procman/sim_localize.yaml: scan-to-map on the saved map, with
# no initial pose (branch and bound finds the robot; the dashboard's initial-pose tool
# corrects it when the map is ambiguous).
extends: sim_scan_to_map.yaml
process:
  map_file: logs/sim_world.yaml
