# cairn-marker-detector: ArUco with sub-pixel corner refinement.
extends: setup.yaml
detector:
  corner_refinement: subpix
  subpix_window_px: 5
  min_marker_perimeter_rate: 0.03
image_in: CAMERA_IMAGE
markers_out: CAMERA_MARKERS
