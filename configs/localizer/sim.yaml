# AMCL on the simulator's default world (configs/sim.yaml): the map comes from
#   build/bin/cairn-map-export --sim-config configs/sim.yaml -o /tmp/cairn_world.yaml
# (pass --config with process.map_file overridden by a preset, or edit map_file).
extends: ../localizer.yaml
process:
  map_file: /tmp/cairn_world.yaml
  lidar_mount_xyyaw: [0.1, 0.0, 0.0]
