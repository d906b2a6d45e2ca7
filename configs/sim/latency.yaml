# Lidar stamps lag the capture by 40 ms; odometry by 10 ms.
extends: ../sim.yaml
effects: {lidar_latency_s: 0.04, odom_latency_s: 0.01}
