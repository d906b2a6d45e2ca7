# The CI smoke test of the calibrator campaign (bench/calib_campaign/campaign.py smoke):
# the Mines rig's configs, at most two SLAM passes.
extends: ../mines/calibrate.yaml
max_passes: 2
# The sweep profile (7-9 SLAM runs more) stays out of CI's time; calib/sweep_profile_test covers it.
calibration:
  selection: {sweep_slam_profile: false}
