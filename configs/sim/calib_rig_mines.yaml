# For the calibrator campaign: a Mines-shaped rig (the BreezySLAM exp1.dat robot): a
# Hokuyo URG-04LX (682 beams over 240 degrees, 4 m) 145 mm ahead of the axle whose scans
# carry no beam times, wheel ticks at the scan rate, no IMU. Declared to cairn-calibrate
# by configs/calib/mines. As a Mines scan, a sweep is captured at once unless an effect
# (effects.unstamped_sweep_s) says otherwise.
extends: ../sim.yaml
encoder_rate_hz: 10.0
lidar:
  model: hokuyo_urg
  mount_xyyaw: [0.145, 0.0, 0.0]
imu: {enabled: false}
effects: {motion_distortion: false}
