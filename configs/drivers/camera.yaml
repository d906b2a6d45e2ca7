# cairn-camera-driver on the robot: the first V4L2 camera at 10 Hz, JPEG on CAMERA_IMAGE (what cairn-marker-detector reads).
camera: {source: "0", rate_hz: 10.0, loop: false, width_px: 640, height_px: 480}
channel: CAMERA_IMAGE
frame_id: camera
encoding: jpeg
latency_correction_s: 0.0
reconnect_initial_s: 0.2
reconnect_max_s: 5.0
