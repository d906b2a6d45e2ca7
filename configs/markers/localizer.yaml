# cairn-marker-localizer with the planar fit over all corners (the most accurate method,
# see bench/markers). analytical.method: fused | pnp | planar; a non-empty mlp_model
# (a prefix written by bench-markers --save-model) switches to the learned model, whose
# mlp: shape must match it.
extends: setup.yaml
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
mlp_model: ""
mlp: {hidden_layers: 2, neurons: 64, max_epochs: 300, budget_madds: 1.0e+9, separate_outputs: false}
gate:
  max_speed_mps: 1.0
  max_turn_rate_radps: 4.0
  margin_m: 0.05
  margin_rad: 0.2
  reacquire_after: 3
markers_in: CAMERA_MARKERS
pose_out: POSE_LOCALIZED
status_out: MARKER_LOCALIZER_STATUS
frame_id: map
child_frame_id: base_link
