# The improved pipeline on cairn-feature-extractor's SCAN_FILTERED (de-skewed with the
# wheels, occlusion and grazing-incidence beams removed) instead of LIDAR_SCAN.
extends: mapper_improved.yaml
process: {scan_channel: SCAN_FILTERED}
