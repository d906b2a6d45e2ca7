# Navigation on a saved map, on the embedded simulator (no mapping):
#   build/bin/cairn-procman up configs/procman/sim_localize.yaml
# `map` writes the simulated world's map to logs/sim_world.yaml (PGM + YAML); cairn-localizer
# finds the robot on it by scan-to-map (POSE_LOCALIZED, TF_MAP_ODOM) and the planner plans on
# it with that pose (configs/planner/saved_map.yaml). The localizer also serves that map on
# MAP (at start, then every process.map_period_s) for the dashboard. To localize on a map you built with
# configs/procman/sim.yaml instead, save it from that run's log,
#   build/bin/cairn-map-export --log logs/cairn-sim-TIME.lcmlog -o logs/my_map.yaml
# and point map_file of configs/localizer/saved_map.yaml and configs/planner/saved_map.yaml at
# it (and drop `map`). Until the map file exists the localizer and the planner stop with
# "map_file" errors and procman restarts them. Click a goal on the dashboard as with sim.yaml.
name: sim_localize
hosts: [local]
commands:
  - name: sim
    host: local
    group: simulation
    exec: build/bin/cairn-sim --config configs/sim/commanded.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: map
    host: local
    group: mapping
    exec: build/bin/cairn-map-export --sim-config configs/sim/commanded.yaml -o logs/sim_world.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: never
    depends_on: []
    stop_timeout_s: 3.0
  - name: localizer
    host: local
    group: estimation
    exec: build/bin/cairn-localizer --config configs/localizer/saved_map.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [sim]
    stop_timeout_s: 3.0
  - name: planner
    host: local
    group: navigation
    exec: build/bin/cairn-planner --config configs/planner/saved_map.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [localizer]
    stop_timeout_s: 3.0
  - name: cmd_mux
    host: local
    group: navigation
    exec: build/bin/cairn-cmd-mux --config configs/cmd_mux.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: logger
    host: local
    group: logging
    # One log per run, named by start time, split every 512 MB.
    exec: build/bin/cairn-logger -q -s -i --split-mb=512 logs/cairn-sim-localize-%Y%m%d-%H%M%S.lcmlog
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: dashboard
    host: local
    group: ui
    exec: build/bin/cairn-dashboard --config configs/dashboard/teleop.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
