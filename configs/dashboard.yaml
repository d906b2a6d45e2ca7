# cairn-dashboard: open http://127.0.0.1:8080/?token=TOKEN. Every action (goal, initial pose, process
# buttons) needs the token, on loopback too; the live view needs it when bound beyond loopback
# (e.g. 0.0.0.0). The token: `token` here, else $CAIRN_DASHBOARD_TOKEN (scripts/run.sh sets one and
# prints the URL), else generated into token_file (mode 0600). It is never written to the log.
bind_address: 127.0.0.1
port: 8080
static_dir: processes/dashboard/web   # the server refuses to start when a file the page needs is missing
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
goal_tolerance_m: 0.2  # sent with every goal clicked on the map
logger_command: logger # the procman command behind the record button (its row gives the button's state)
max_plot_series: 8     # per page
max_map_cells: 64000000 # a larger MAP/COSTMAP is dropped and counted (the dashboard keeps ~3 bytes a cell)
teleop:                # manual driving from the page (arrow keys or the pad; released = stop)
  channel: CMD_VEL      # straight to the base; with cairn-cmd-mux: configs/dashboard/teleop.yaml (CMD_VEL_TELEOP)
  max_speed_mps: 0.3
  max_yaw_rate_radps: 1.0
  timeout_s: 0.3       # a page that drove and went silent this long gets one stop from the server
playback:              # LCM logs played back in the page, never onto the live bus
  logs_dir: logs
  max_sessions: 4
