# The ArUco mode without odometry: every marker pose that passes the jump gate goes out
# on POSE_LOCALIZED at its image stamp; frames without one publish nothing.
extends: aruco.yaml
process: {odometry_channel: ""}
