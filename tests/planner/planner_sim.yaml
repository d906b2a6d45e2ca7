# cairn-planner against cairn-sim without SLAM: the map the test publishes is in the
# odom frame (the world shifted by the sim's start pose), so the planner follows
# ODOM_WHEEL, which cairn-sim integrates from the wheels starting at identity.
extends: ../../configs/planner.yaml
channels: {pose: ODOM_WHEEL, pose_type: wheel_odometry_t}
