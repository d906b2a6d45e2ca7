# Intel: odometry poses only, no IMU.
extends: ../calibrate.yaml
channels: {wheel_source: odometry}
calibration:
  selection: {candidates: [wheel_radii, track_width, lidar_mount, lidar_time_offset]}
