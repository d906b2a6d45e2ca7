# bench-markers: a 5 cm x 5 cm patch of the field at four headings, on grids of 10, 5,
# 2.5 and 1 mm; training images with mild noise, the held-out trajectory with salt and
# pepper, motion blur, occluders and exposure changes the training never had.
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
held_out_headings: path
search: true
seed: 1
folds: 5
bo_grid: 0
bo_max_samples: 800
# ANN_MLP refuses hidden layers of one neuron, so the neuron range starts at 2.
bo: {initial_points: 10, iterations: 20, min_layers: 1, max_layers: 11, min_neurons: 2, max_neurons: 1001, seed: 1}
mlp: {hidden_layers: 2, neurons: 64, max_epochs: 300, budget_madds: 1.0e+9, separate_outputs: false}
