# A minute-long smoke run of bench-markers: two coarse grids, a short search.
extends: bench.yaml
grid_steps_m: [0.01, 0.005]
held_out_frames: 60
bo: {initial_points: 2, iterations: 1}
mlp: {budget_madds: 1.0e+8, max_epochs: 50}
