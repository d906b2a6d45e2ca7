# configs/mapper/sim.yaml with the overlapping-submaps trimmer off: the graph keeps every submap
# and node (bench/mapper_memory/run.py's "before").
extends: ../../configs/mapper/sim.yaml
pose_graph: {overlapping_submaps_trimmer: {enabled: false}}
