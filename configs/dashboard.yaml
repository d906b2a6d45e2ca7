# cairn-dashboard: open http://127.0.0.1:8080/?token=TOKEN. Every action (goal, initial pose, process
# buttons) needs the token, on loopback too; the live view needs it when bound beyond loopback
# (e.g. 0.0.0.0). The token: `token` here, else $CAIRN_DASHBOARD_TOKEN (scripts/run.sh sets one and
# prints the URL), else generated into token_file (mode 0600). It is never written to the log.
bind_address: 127.0.0.1
port: 8080
static_dir: processes/dashboard/web
msgpack_js: processes/dashboard/web/node_modules/@msgpack/msgpack/dist.umd/msgpack.min.js
max_scan_rate_hz: 10.0
max_pose_rate_hz: 20.0
tile_size: 64
max_queued_frames: 64
max_message_bytes: 65536
token: ""
token_file: logs/dashboard.token
allowed_hosts: []      # Host names users type beyond 127.0.0.1/localhost (e.g. the robot's name)
allowed_origins: []    # other origins whose pages may connect, e.g. "http://laptop:8080"
idle_timeout_s: 30.0   # a WebSocket that answers no ping for this long is dropped
max_clients: 32
