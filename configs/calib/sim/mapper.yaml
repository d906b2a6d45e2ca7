# The SLAM the stack runs on cairn-sim, with its declared lidar mount.
extends: ../../mapper/sim.yaml
