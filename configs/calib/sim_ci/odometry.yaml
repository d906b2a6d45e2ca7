extends: ../sim/odometry.yaml
