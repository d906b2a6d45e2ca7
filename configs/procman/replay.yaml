# The stack over a recorded log instead of sensors: lcm-logplayer replays
# logs/replay.lcmlog (link or copy a log there) in real time.
#   build/bin/cairn-procman up configs/procman/replay.yaml
name: replay
hosts: [local]
commands:
  - name: player
    host: local
    group: source
    exec: lcm-logplayer logs/replay.lcmlog
    env: []
    working_directory: ""
    auto_start: true
    restart: never
    depends_on: []
    stop_timeout_s: 2.0
