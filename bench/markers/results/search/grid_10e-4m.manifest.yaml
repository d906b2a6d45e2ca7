name: grid_10e-4m
seed: 4
field_file: bench/markers/../../configs/markers/setup.yaml
grid:
  x_min_m: 0.59999999999999998
  x_max_m: 0.65000000000000002
  y_min_m: 0.5
  y_max_m: 0.55000000000000004
  step_m: 0.001
  headings_rad:
    - 0
    - 1.5708
    - 3.1415999999999999
    - -1.5708
effects:
  gain: 1
  gain_jitter: 0.050000000000000003
  offset: 0
  gamma: 1
  blur_sigma_px: 0.5
  motion_blur_px: 0
  noise_sigma: 2
  salt_pepper_fraction: 0
  occluders: 0
  occluder_radius_px: 20
frames: 10404
samples: 62065
csv_file: grid_10e-4m.csv
