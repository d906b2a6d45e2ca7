# Seed 002's experiment in simulation: wheel slip the odometry does not model (the wet
# east corridor and a gravel strip, configs/sim/fusion_slip_vibration.yaml), a noisier
# consumer-grade gyro and accelerometer, and the lidar's motion distortion (on by default).
# run.sh sets the route speed and the seed.
extends: ../../configs/sim/fusion_slip_vibration.yaml
imu: {gyro_noise_radps: 0.01, accel_noise_mps2: 0.1}
effects: {motion_distortion: true}
