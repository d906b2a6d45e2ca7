# Robot and laptop together, run from the laptop: a deputy on each machine
#   robot$  build/bin/cairn-deputy --host robot --lcm-url "udpm://239.255.76.67:7667?ttl=1"
#   laptop$ build/bin/cairn-deputy --host laptop --lcm-url "udpm://239.255.76.67:7667?ttl=1"
#   laptop$ build/bin/cairn-sheriff --config configs/procman/laptop.yaml --lcm-url "udpm://239.255.76.67:7667?ttl=1"
# (ttl=1 so that multicast crosses the link between the two; both share the repo layout).
# Drivers, fusion and mapping on the robot; dashboard, planner and logger on the laptop.
name: laptop
hosts: [robot, laptop]
commands:
  - name: sensors
    host: robot
    group: drivers
    exec: build/bin/cairn-sim --config configs/sim.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: fusion
    host: robot
    group: estimation
    exec: build/bin/cairn-fusion --config configs/fusion.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [sensors]
    stop_timeout_s: 3.0
  - name: mapper
    host: robot
    group: mapping
    exec: build/bin/cairn-mapper --config configs/mapper/sim.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [sensors]
    stop_timeout_s: 10.0
  - name: planner
    host: laptop
    group: navigation
    exec: build/bin/cairn-planner --config configs/planner.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [mapper]
    stop_timeout_s: 3.0
  - name: dashboard
    host: laptop
    group: ui
    exec: build/bin/cairn-dashboard --config configs/dashboard.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: logger
    host: laptop
    group: logging
    exec: lcm-logger -q -s -i --split-mb=512 logs/cairn-laptop-%Y%m%d-%H%M%S.lcmlog
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
