# An ideal instantaneous lidar: every beam of a sweep captured at once.
extends: ../sim.yaml
effects: {motion_distortion: false}
