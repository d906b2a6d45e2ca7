# cairn-mapper on the Kuemmerle benchmark's intel log (cairn-import intel.sort.bag).
extends: ../../mapper/imported.yaml
process: {lidar_mount_xyyaw: [0.0, 0.0, 0.0]}   # declared (cairn-calibrate checks it), as intel.sort.bag's tf_static
