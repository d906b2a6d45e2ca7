# cairn-sim for bench/mapping_sim: the default world and route at 0.9 m/s, so that a 250 s
# log drives the corridor loop about twice (revisits every corridor and the hall) instead of
# once and a half. Motion distortion grows with the speed.
extends: ../../configs/sim.yaml
route: {speed_mps: 0.9}
