# cairn-dashboard: open http://127.0.0.1:8080/. Binding beyond loopback (e.g. 0.0.0.0) needs a
# token for every action: set one here, or one is generated and printed with the URL.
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
