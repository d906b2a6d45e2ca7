# Scan-to-map localization on the simulator's default world (see sim.yaml for the map).
extends: sim.yaml
algorithm: scan_to_map
update_min_distance_m: 0.1
update_min_angle_deg: 5.0
beams: {max_beams: 360, min_range_m: 0.0, max_range_m: 0.0}
