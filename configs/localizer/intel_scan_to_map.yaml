# Scan-to-map on intel (see intel.yaml).
extends: intel.yaml
algorithm: scan_to_map
update_min_distance_m: 0.1
update_min_angle_deg: 5.0
beams: {max_beams: 361, min_range_m: 0.0, max_range_m: 30.0}
