# A smoke run of bench-markers-grids: two coarse grids, two trials each.
extends: grids.yaml
grid_steps_m: [0.025, 0.0125]
held_out_frames: 40
baseline: {budget_madds: 1.0e+7}
bo: {initial_points: 1, iterations: 1}
