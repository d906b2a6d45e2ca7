# The full navigating stack on the embedded simulator, on one machine (scripts/run.sh):
#   build/bin/cairn-procman up configs/procman/sim.yaml
# The simulated robot drives on CMD_VEL: click a goal on the dashboard's map (drag for its
# heading) and the planner takes it there while the mapper builds the map. Teleop from the
# page (CMD_VEL_TELEOP) overrides the planner (CMD_VEL_NAV) through cairn-cmd-mux and hands
# back half a second after the key is released.
# Paths are relative to the repo root; LCM_DEFAULT_URL is inherited from the caller.
name: sim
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
  - name: features
    host: local
    group: estimation
    exec: build/bin/cairn-feature-extractor --config configs/feature_extractor.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [sim]
    stop_timeout_s: 3.0
  - name: fusion
    host: local
    group: estimation
    exec: build/bin/cairn-fusion --config configs/fusion/aukf.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [sim]
    stop_timeout_s: 3.0
  - name: mapper
    host: local
    group: mapping
    exec: build/bin/cairn-mapper --config configs/mapper/sim_fused.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [fusion]
    stop_timeout_s: 10.0
  - name: planner
    host: local
    group: navigation
    exec: build/bin/cairn-planner --config configs/planner/mapping.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [mapper]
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
    exec: build/bin/cairn-logger -q -s -i --split-mb=512 logs/cairn-sim-%Y%m%d-%H%M%S.lcmlog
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
