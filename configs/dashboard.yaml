# cairn-dashboard: open http://127.0.0.1:8080/ (bind 0.0.0.0 to reach it from the robot's network).
bind_address: 127.0.0.1
port: 8080
static_dir: processes/dashboard/web
msgpack_js: processes/dashboard/web/node_modules/@msgpack/msgpack/dist.umd/msgpack.min.js
max_scan_rate_hz: 10.0
max_pose_rate_hz: 20.0
tile_size: 64
max_queued_frames: 64
