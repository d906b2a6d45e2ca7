# bench-markers-grids: the study's per-grid search. The patch at four headings on grids
# of 10, 5, 2.5 and 1 mm (144 / 484 / 1764 / 10 404 frames); the held-out loop through
# the patch at the same headings (its positions on no grid) with image effects the
# training never had. Baseline: the MLP shape bench.yaml starts from, 2 x 64. The search:
# 4 random shapes and 4 by expected improvement on each grid's 5-fold CV objective; each
# fit bounded by 2e8 multiply-adds (a shape too large for one epoch trains on a subset), so
# the search's time is about the same for every shape and grid.
setup_file: ../../configs/markers/setup.yaml
region: {x_min_m: 0.60, x_max_m: 0.65, y_min_m: 0.50, y_max_m: 0.55, step_m: 0.01,
         headings_rad: [0.0, 1.5708, 3.1416, -1.5708]}
grid_steps_m: [0.01, 0.005, 0.0025, 0.001]
training_effects:
  {gain: 1.0, gain_jitter: 0.05, offset: 0.0, gamma: 1.0, blur_sigma_px: 0.5, motion_blur_px: 0.0,
   noise_sigma: 2.0, salt_pepper_fraction: 0.0, occluders: 0, occluder_radius_px: 20.0}
held_out_effects:
  {gain: 0.8, gain_jitter: 0.3, offset: 20.0, gamma: 1.3, blur_sigma_px: 0.8, motion_blur_px: 3.0,
   noise_sigma: 6.0, salt_pepper_fraction: 0.002, occluders: 1, occluder_radius_px: 15.0}
held_out_frames: 300
seed: 1
folds: 5
baseline: {hidden_layers: 2, neurons: 64, max_epochs: 300, budget_madds: 2.0e+8, train_method: backprop}
bo: {initial_points: 4, iterations: 4, min_layers: 1, max_layers: 11, min_neurons: 2, max_neurons: 1001, seed: 1}
