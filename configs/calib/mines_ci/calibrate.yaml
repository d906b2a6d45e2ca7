# The CI smoke test of the calibrator campaign (bench/calib_campaign/campaign.py smoke):
# the Mines rig's configs, at most two SLAM passes.
extends: ../mines/calibrate.yaml
max_passes: 2
