# cairn-mapper on cairn-sim's raw LIDAR_SCAN without its own de-skew (the bench's "raw" row):
# every sweep mapped as if all its beams were taken at the scan stamp.
extends: ../../configs/mapper/sim.yaml
process: {deskew: {enabled: false, max_extrapolation_s: 0.05}}
