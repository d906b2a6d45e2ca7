# configs/fusion.yaml with GPS fixes fused (x, y through the local ENU frame of the
# first fix; the simulator's world axes are east and north and the robot starts facing
# east, so the ENU axes are the odom axes). Position and yaw get process noise, so that
# the fixes can pull a drifting dead-reckoned estimate back.
extends: ../../configs/fusion.yaml
fusion:
  filter:
    process_noise_density: [0.01, 0.01, 1.0e-4, 0.05, 0.001, 0.001, 0.1, 1.0e-8]
  gps:
    enabled: true
