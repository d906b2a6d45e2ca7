# cairn-mapper's particle filter on the Kuemmerle benchmark's intel log (lidar mount from its tf_static).
extends: rbpf.yaml
process: {lidar_mount_xyyaw: [0.0, 0.0, 0.0]}
