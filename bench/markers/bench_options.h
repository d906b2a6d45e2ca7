#pragma once

// What the marker benches run. cairn-bench-markers (bench.yaml): every model on the same
// splits: a training grid over all headings, a tuning trajectory and a reporting
// trajectory at headings and positions the grid never had, the reporting trajectory
// again with image effects the training never had. cairn-bench-markers-grids
// (grids.yaml): the study's per-grid search of the MLP's shape.

#include <string>
#include <vector>

#include "core/options.h"
#include "markers/bayes_opt.h"
#include "markers/dataset.h"
#include "markers/image_effects.h"
#include "markers/learned_model.h"

namespace cairn::markers {

// One learned model of the comparison: its concept and learner over `learned`'s options,
// and the values of the learner's one tuned knob tried on the tuning split (mlp: neurons
// per hidden layer, rf: max_depth, svm: gamma, knn: k, gb: max_depth, cnn: epochs);
// empty = as configured.
struct ModelEntry {
  std::string name;
  std::string concept = "per_marker";
  std::string learner = "mlp";
  PerMarkerOptions per_marker;
  std::vector<double> tune;
  bool cross_validate = true;  // 5-fold CV on the training grid as well
  template <class V> void visit(V& v) {
    v("name", name);
    v("concept", concept, options::OneOf{"per_marker", "frame", "image"});
    v("learner", learner, options::OneOf{"mlp", "rf", "svm", "knn", "gb", "cnn"});
    v("per_marker", per_marker);
    v("tune", tune);
    v("cross_validate", cross_validate);
  }
  bool isValid(std::string* error) const {
    if ((concept == "image") != (learner == "cnn")) {
      *error = "the image concept is the CNN's and only the CNN's";
      return false;
    }
    return true;
  }
};

// A trajectory split: the held-out loop (Lissajous, `phase` turns of the figure along
// it) driven in parts at headings offset_deg + k * heading_step_deg.
struct SplitOptions {
  std::string name;
  double heading_offset_deg = 7.5;
  double phase = 0.0;
  std::string effects = "training";  // training, unseen
  int64_t seed = 200;
  template <class V> void visit(V& v) {
    v("name", name);
    v("heading_offset_deg", heading_offset_deg, options::Range(-360.0, 360.0));
    v("phase", phase, options::Range(0.0, 1.0));
    v("effects", effects, options::OneOf{"training", "unseen"});
    v("seed", seed);
  }
};

struct BenchOptions {
  std::string setup_file = "../../configs/markers/setup.yaml";  // relative to this file
  GridSpec region;              // the training grid; its headings_rad are replaced by heading_step_deg's
  double heading_step_deg = 15.0;
  ImageEffects training_effects;
  ImageEffects unseen_effects;
  int trajectory_frames = 240;
  SplitOptions tuning;
  std::vector<SplitOptions> reporting;
  int64_t seed = 1;
  int folds = 5;
  LearnedModelOptions learned;  // every model's options but its concept, learner and tuned knob
  std::vector<ModelEntry> models;
  template <class V> void visit(V& v) {
    v("setup_file", setup_file);
    v("region", region);
    v("heading_step_deg", heading_step_deg, options::Range(0.1, 360.0));
    v("training_effects", training_effects);
    v("unseen_effects", unseen_effects);
    v("trajectory_frames", trajectory_frames, options::Range(1, 1000000));
    v("tuning", tuning);
    v("reporting", reporting);
    v("seed", seed);
    v("folds", folds, options::Range(2, 100));
    v("learned", learned);
    v("models", models);
  }
};

struct GridBenchOptions {
  std::string setup_file = "../../configs/markers/setup.yaml";
  GridSpec region;  // its step_m is replaced by each of grid_steps_m
  std::vector<double> grid_steps_m = {0.01, 0.005, 0.0025, 0.001};
  ImageEffects training_effects;
  ImageEffects held_out_effects;
  int held_out_frames = 300;
  int64_t seed = 1;
  int folds = 5;
  MlpOptions baseline;  // the non-optimised row; its epochs and budget serve every fit
  BayesOptOptions bo;
  template <class V> void visit(V& v) {
    v("setup_file", setup_file);
    v("region", region);
    v("grid_steps_m", grid_steps_m);
    v("training_effects", training_effects);
    v("held_out_effects", held_out_effects);
    v("held_out_frames", held_out_frames, options::Range(1, 1000000));
    v("seed", seed);
    v("folds", folds, options::Range(2, 100));
    v("baseline", baseline);
    v("bo", bo);
  }
};

}  // namespace cairn::markers
