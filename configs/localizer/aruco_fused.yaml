# The ArUco mode with the per-marker poses fused by weight with outlier rejection (the analytical baseline).
extends: aruco.yaml
analytical: {method: fused}
