# cairn-camera-sim: the robot drives a figure-eight over the middle of the field, the
# camera sends 10 frames a second with mild noise, blur and exposure changes; wheel
# odometry (2 % long, drifting 0.05 rad per metre, with noise) and the truth at 50 Hz.
extends: setup.yaml
effects:
  gain: 1.0
  gain_jitter: 0.1
  offset: 0.0
  gamma: 1.0
  blur_sigma_px: 0.6
  motion_blur_px: 0.0
  noise_sigma: 3.0
  salt_pepper_fraction: 0.0
  occluders: 0
  occluder_radius_px: 20.0
region: {x_min_m: 0.3, x_max_m: 1.4, y_min_m: 0.3, y_max_m: 0.9, step_m: 0.01, headings_rad: [0.0]}
loop_period_s: 30.0
rate_hz: 10.0
odometry_rate_hz: 50.0
odometry: {scale_error: 0.02, yaw_drift_rad_per_m: 0.05, sigma_xy_per_sqrt_m: 0.01, sigma_yaw_per_sqrt_m: 0.01,
           sigma_yaw_per_sqrt_rad: 0.01}
blind_period_s: 0.0
blind_s: 0.0
encoding: png
seed: 1
image_out: CAMERA_IMAGE
odometry_out: ODOM_WHEEL
truth_out: GROUND_TRUTH
frame_id: camera
