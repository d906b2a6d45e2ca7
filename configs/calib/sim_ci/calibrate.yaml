# The CI runs of tests/calib: short simulated logs, at most two SLAM passes.
extends: ../sim/calibrate.yaml
max_passes: 2
# The sweep profile (7-9 SLAM runs more) stays out of CI's time; calib/sweep_profile_test covers it.
calibration:
  selection: {sweep_slam_profile: false}
