# Intel: odometry poses only, no IMU.
extends: ../calibrate.yaml
channels: {wheel_source: odometry}
calibration:
  # Scans come at about 5 Hz with pauses: a window ends only at gaps over 1.5 s.
  windows: {max_gap_s: 1.5, eval_length_m: 1.0}
  selection: {candidates: [wheel_radii, track_width, lidar_mount, lidar_time_offset, range_scale, range_bias, region_slip, lidar_sweep]}
  # 45 minutes of revisits: coarser map buckets and fewer queried scans keep the
  # scan-to-map residuals (and the range bias search) to seconds.
  scan_residuals: {voxel_m: 0.05, bucket_s: 30.0, scan_stride: 10, beam_stride: 3}
