# bench-markers: every model on the same splits. Training: the 5 cm x 5 cm patch on a
# 10 mm grid at every 15 degrees of heading, mild image noise. Tuning split (each
# learner's one knob is chosen on it): the loop through the patch at headings 5 + k * 15
# degrees. Reporting splits, never looked at while choosing anything: the loop at other
# points at headings 7.5 + k * 15 degrees (the farthest from any trained heading), with the
# training's image effects and with salt and pepper, motion blur, occluders and
# exposure changes the training never had. (The run at 606a5bf reported on phase 0, seeds
# 201 / 301; once those had been read, the next run reports on points and seeds not yet seen.)
setup_file: ../../configs/markers/setup.yaml
region: {x_min_m: 0.60, x_max_m: 0.65, y_min_m: 0.50, y_max_m: 0.55, step_m: 0.01, headings_rad: [0.0]}
heading_step_deg: 15.0
training_effects:
  {gain: 1.0, gain_jitter: 0.05, offset: 0.0, gamma: 1.0, blur_sigma_px: 0.5, motion_blur_px: 0.0,
   noise_sigma: 2.0, salt_pepper_fraction: 0.0, occluders: 0, occluder_radius_px: 20.0}
unseen_effects:
  {gain: 0.8, gain_jitter: 0.3, offset: 20.0, gamma: 1.3, blur_sigma_px: 0.8, motion_blur_px: 3.0,
   noise_sigma: 6.0, salt_pepper_fraction: 0.002, occluders: 1, occluder_radius_px: 15.0}
trajectory_frames: 240
tuning: {name: "tuning (headings +5°)", heading_offset_deg: 5.0, phase: 0.37, effects: training, seed: 101}
reporting:
  - {name: "unseen headings + positions", heading_offset_deg: 7.5, phase: 0.71, effects: training, seed: 202}
  - {name: "+ unseen image effects", heading_offset_deg: 7.5, phase: 0.71, effects: unseen, seed: 302}
seed: 1
folds: 5
learned:
  concept: per_marker
  per_marker: {id_input: one_hot, corners: false, target: field}
  regressor:
    kind: mlp
    mlp: {hidden_layers: 2, neurons: 64, max_epochs: 300, budget_madds: 1.0e+9, train_method: backprop}
    rf: {trees: 100, max_depth: 20, min_samples: 2}
    svm: {c: 1.0, gamma: 0.05, epsilon: 0.002}
    knn: {k: 5, distance_weighted: true}
    gb: {rounds: 200, max_depth: 4, learning_rate: 0.1, min_samples: 5}
  cnn: {input_width: 80, input_height: 60, channels: [8, 16, 32], hidden: 64, epochs: 30, batch: 16,
        learning_rate: 0.001, seed: 1}
# The study's per-marker features (one-hot id, rvec, tvec -> field pose) for every
# learner; then the same learners on the marker's kind, rvec, tvec and corners -> the
# robot's pose in the marker's floor frame; concept 1; the CNN.
models:
  - {name: mlp, concept: per_marker, learner: mlp, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [16, 64], cross_validate: true}
  - {name: rf, concept: per_marker, learner: rf, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [10, 20], cross_validate: true}
  - {name: svm, concept: per_marker, learner: svm, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [0.05, 0.2], cross_validate: true}
  - {name: knn, concept: per_marker, learner: knn, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [1, 5, 15], cross_validate: true}
  - {name: gb, concept: per_marker, learner: gb, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [3, 6], cross_validate: true}
  - {name: mlp marker frame, concept: per_marker, learner: mlp, per_marker: {id_input: kind, corners: true, target: marker}, tune: [16, 64], cross_validate: true}
  - {name: rf marker frame, concept: per_marker, learner: rf, per_marker: {id_input: kind, corners: true, target: marker}, tune: [10, 20], cross_validate: true}
  - {name: svm marker frame, concept: per_marker, learner: svm, per_marker: {id_input: kind, corners: true, target: marker}, tune: [0.05, 0.2], cross_validate: true}
  - {name: knn marker frame, concept: per_marker, learner: knn, per_marker: {id_input: kind, corners: true, target: marker}, tune: [1, 5, 15], cross_validate: true}
  - {name: gb marker frame, concept: per_marker, learner: gb, per_marker: {id_input: kind, corners: true, target: marker}, tune: [3, 6], cross_validate: true}
  - {name: concept 1 mlp, concept: frame, learner: mlp, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [16, 64], cross_validate: false}
  - {name: cnn, concept: image, learner: cnn, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [], cross_validate: false}
