# The Mines log has no IMU: the gyro effect cannot be tested and is left out.
extends: ../calibrate.yaml
max_passes: 5
calibration:
  windows: {length_s: 2.0, eval_length_m: 1.0}
  selection: {candidates: [wheel_radii, track_width, lidar_mount, lidar_time_offset, range_scale, range_bias, region_slip, lidar_sweep]}
