# The robot on its own: sensors (the simulator stands in for the drivers until
# processes/drivers lands), fusion and mapping, recorded on the robot.
#   build/bin/cairn-procman up configs/procman/robot.yaml
name: robot
hosts: [robot]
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
  - name: logger
    host: robot
    group: logging
    exec: lcm-logger -q -s -i --split-mb=512 logs/cairn-robot-%Y%m%d-%H%M%S.lcmlog
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
