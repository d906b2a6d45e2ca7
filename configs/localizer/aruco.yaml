# cairn-localizer's ArUco mode on the RobotAtFactory 4.0 field (configs/markers/):
# CAMERA_MARKERS (cairn-marker-detector) -> the planar fit over all corners (the most
# accurate method, bench/markers) -> an EKF moved by wheel odometry (ODOM_WHEEL) and
# corrected by each marker pose -> POSE_LOCALIZED and TF_MAP_ODOM at every odometry
# message. analytical.method: fused | pnp | planar; a non-empty learned_model (a model
# file written by cairn-bench-markers, relative to this file) switches to that learned
# model (per-marker, concept 1, or the CNN, which reads process.image_channel instead of
# the markers). Presets: aruco_fused.yaml, aruco_markers_only.yaml.
extends: ../markers/setup.yaml
algorithm: aruco
analytical:
  method: planar
  max_viewing_angle_deg: 70.0
  max_joint_viewing_angle_deg: 85.0
  min_side_px: 12.0
  max_marker_reprojection_px: 3.0
  outlier_distance_m: 0.05
  outlier_yaw_deg: 10.0
  max_height_error_m: 0.03
  max_tilt_deg: 10.0
  corner_sigma_px: 0.5
  planar_iterations: 15
learned_model: ""
# Markers only (no odometry): a pose further from the last one than the robot could move is held back.
gate:
  max_speed_mps: 1.0
  max_turn_rate_radps: 4.0
  margin_m: 0.05
  margin_rad: 0.2
  reacquire_after: 3
# With odometry: its error growth, floors on a marker pose's covariance, the chi-square
# gate on a marker pose, and how many rejected poses in a row must agree before a restart.
filter:
  sigma_xy_per_sqrt_m: 0.02
  sigma_yaw_per_sqrt_m: 0.02
  sigma_yaw_per_sqrt_rad: 0.03
  min_marker_sigma_xy_m: 0.002
  min_marker_sigma_yaw_rad: 0.004
  gate_chi2: 16.27
  agree_before_reset: 3
  agree_distance_m: 0.05
  agree_yaw_rad: 0.1
process:
  markers_channel: CAMERA_MARKERS
  image_channel: CAMERA_IMAGE
  odometry_channel: ODOM_WHEEL
  odometry_type: wheel_odometry_t
  initial_pose_channel: INITIAL_POSE
  pose_channel: POSE_LOCALIZED
  correction_channel: TF_MAP_ODOM
  status_channel: LOCALIZATION_STATUS
  marker_status_channel: MARKER_LOCALIZER_STATUS
  initial_sigma_xyyaw: [0.05, 0.05, 0.1]
  max_odometry_gap_s: 0.5
  stale_after_s: 1.0
  lost_std_m: 0.1
