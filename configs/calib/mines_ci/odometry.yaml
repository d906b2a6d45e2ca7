extends: ../mines/odometry.yaml
