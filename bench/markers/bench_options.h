#pragma once

// What bench-markers runs: datasets on pose grids, the held-out trajectory with image
// noise the training never saw, and the learned model's search.

#include <string>
#include <vector>

#include "core/options.h"
#include "markers/bayes_opt.h"
#include "markers/dataset.h"
#include "markers/image_effects.h"
#include "markers/mlp_localizer.h"

namespace cairn::markers {

struct BenchOptions {
  std::string setup_file = "../../configs/markers/setup.yaml";  // relative to this file
  GridSpec region;                       // its step_m is replaced by each of grid_steps_m
  std::vector<double> grid_steps_m = {0.01, 0.005, 0.0025, 0.001};
  ImageEffects training_effects;
  ImageEffects held_out_effects;
  int held_out_frames = 300;
  // "path": heading along the loop (headings the grid never had); "grid": the loop at
  // the grid's headings, so only the image effects are new.
  std::string held_out_headings = "path";
  bool search = true;                    // false: no optimisation, mlp's own shape
  int64_t seed = 1;
  int folds = 5;
  int bo_grid = 0;                       // index into grid_steps_m of the grid the search runs on
  int bo_max_samples = 2000;             // the search trains on at most this many samples
  BayesOptOptions bo;
  MlpOptions mlp;                        // epochs and budget; the shape comes from the search
  template <class V> void visit(V& v) {
    v("setup_file", setup_file);
    v("region", region);
    v("grid_steps_m", grid_steps_m);
    v("training_effects", training_effects);
    v("held_out_effects", held_out_effects);
    v("held_out_frames", held_out_frames, options::Range(1, 1000000));
    v("held_out_headings", held_out_headings, options::OneOf{"path", "grid"});
    v("search", search);
    v("seed", seed);
    v("folds", folds, options::Range(2, 100));
    v("bo_grid", bo_grid, options::Range(0, 100));
    v("bo_max_samples", bo_max_samples, options::Range(10, 10000000));
    v("bo", bo);
    v("mlp", mlp);
  }
};

}  // namespace cairn::markers
