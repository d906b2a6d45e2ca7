# A smoke run of bench-markers (about a minute): four headings, short splits, small models.
extends: bench.yaml
region: {step_m: 0.025}
heading_step_deg: 90.0
trajectory_frames: 24
learned:
  regressor:
    mlp: {budget_madds: 1.0e+7}
    rf: {trees: 10}
    gb: {rounds: 20}
  cnn: {epochs: 2}
models:
  - {name: mlp, concept: per_marker, learner: mlp, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [8, 16], cross_validate: true}
  - {name: rf, concept: per_marker, learner: rf, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [], cross_validate: true}
  - {name: svm, concept: per_marker, learner: svm, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [], cross_validate: true}
  - {name: knn marker frame, concept: per_marker, learner: knn, per_marker: {id_input: kind, corners: true, target: marker}, tune: [1, 5], cross_validate: true}
  - {name: gb, concept: per_marker, learner: gb, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [], cross_validate: true}
  - {name: concept 1 mlp, concept: frame, learner: mlp, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [], cross_validate: false}
  - {name: cnn, concept: image, learner: cnn, per_marker: {id_input: one_hot, corners: false, target: field}, tune: [], cross_validate: false}
