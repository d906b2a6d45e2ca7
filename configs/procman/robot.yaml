# The robot on its own: the device drivers (processes/drivers), fusion and mapping,
# recorded on the robot. Device paths are in configs/drivers/*.yaml. cairn-cmd-mux is the only
# publisher of CMD_VEL (the base driver's input): a planner (CMD_VEL_NAV) or the dashboard's
# teleop (CMD_VEL_TELEOP, configs/dashboard/teleop.yaml) on another machine go through it, and
# the robot stops on its own side when they fall silent (configs/cmd_mux.yaml).
#   build/bin/cairn-procman up configs/procman/robot.yaml
name: robot
hosts: [robot]
commands:
  - name: lidar
    host: robot
    group: drivers
    exec: build/bin/cairn-lidar-driver --config configs/drivers/lidar.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: base
    host: robot
    group: drivers
    exec: build/bin/cairn-base-driver --config configs/drivers/base.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: imu
    host: robot
    group: drivers
    exec: build/bin/cairn-imu-driver --config configs/drivers/imu.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: gps
    host: robot
    group: drivers
    exec: build/bin/cairn-gps-driver --config configs/drivers/gps.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
  - name: camera
    host: robot
    group: drivers
    exec: build/bin/cairn-camera-driver --config configs/drivers/camera.yaml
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
    depends_on: [base, imu]
    stop_timeout_s: 3.0
  - name: mapper
    host: robot
    group: mapping
    exec: build/bin/cairn-mapper --config configs/mapper/sim.yaml
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: [lidar, base]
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
  - name: logger
    host: robot
    group: logging
    exec: build/bin/cairn-logger -q -s -i --split-mb=512 logs/cairn-robot-%Y%m%d-%H%M%S.lcmlog
    env: []
    working_directory: ""
    auto_start: true
    restart: on_failure
    depends_on: []
    stop_timeout_s: 3.0
