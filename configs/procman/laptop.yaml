# Robot and laptop together, run from the laptop: a deputy on each machine
#   robot$  build/bin/cairn-deputy --host robot --lcm-url "udpm://239.255.76.67:7667?ttl=1"
#   laptop$ build/bin/cairn-deputy --host laptop --lcm-url "udpm://239.255.76.67:7667?ttl=1"
#   laptop$ build/bin/cairn-sheriff --config configs/procman/laptop.yaml --lcm-url "udpm://239.255.76.67:7667?ttl=1"
# (ttl=1 so that multicast crosses the link between the two; both share the repo layout).
# The default deployment (sim.yaml) split across the two: the simulated robot (commanded, it
# drives on CMD_VEL), feature extraction, fusion, the mapper and cairn-cmd-mux on the robot;
# the planner, the dashboard and the logger on the laptop. The planner (CMD_VEL_NAV) and the
# dashboard's teleop (CMD_VEL_TELEOP) cross the link to the mux, which alone drives the base
# (CMD_VEL): when the link drops, both inputs fall silent and the mux stops the robot after
# its timeout (configs/cmd_mux.yaml), on the robot's side of the link.
name: laptop
hosts: [robot, laptop]
commands:
  - name: sensors
    host: robot
    group: drivers
    exec: build/bin/cairn-sim --config configs/sim/commanded.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: features
    host: robot
    group: estimation
    exec: build/bin/cairn-feature-extractor --config configs/feature_extractor.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [sensors]
    stop_timeout_s: 3.0
  - name: fusion
    host: robot
    group: estimation
    exec: build/bin/cairn-fusion --config configs/fusion/aukf.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [sensors]
    stop_timeout_s: 3.0
  - name: mapper
    host: robot
    group: mapping
    exec: build/bin/cairn-mapper --config configs/mapper/sim_fused.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [fusion]
    stop_timeout_s: 10.0
  - name: cmd_mux
    host: robot
    group: navigation
    exec: build/bin/cairn-cmd-mux --config configs/cmd_mux.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: planner
    host: laptop
    group: navigation
    exec: build/bin/cairn-planner --config configs/planner/mapping.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [mapper]
    stop_timeout_s: 3.0
  - name: dashboard
    host: laptop
    group: ui
    exec: build/bin/cairn-dashboard --config configs/dashboard/teleop.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: logger
    host: laptop
    group: logging
    exec: build/bin/cairn-logger -q -s -i --split-mb=512 logs/cairn-laptop-%Y%m%d-%H%M%S.lcmlog
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
