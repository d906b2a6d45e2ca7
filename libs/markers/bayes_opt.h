#pragma once

// Bayesian optimisation of an MLP's shape: a Gaussian process (Matérn 5/2, length scale
// chosen by marginal likelihood) on (layers, log neurons) scaled to [0, 1]², fitted to
// log objectives, and expected improvement maximised over every integer point of the
// box. Random initial points, then one evaluation per iteration; all from a seed.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/options.h"

namespace cairn::markers {

struct BayesOptOptions {
  int initial_points = 10;
  int iterations = 20;
  int min_layers = 1;
  int max_layers = 11;
  int min_neurons = 1;
  int max_neurons = 1001;
  uint64_t seed = 1;
  template <class V> void visit(V& v) {
    v("initial_points", initial_points, options::Range(0, 1000));
    v("iterations", iterations, options::Range(0, 1000));
    v("min_layers", min_layers, options::Range(1, 100));
    v("max_layers", max_layers, options::Range(1, 100));
    v("min_neurons", min_neurons, options::Range(1, 100000));
    v("max_neurons", max_neurons, options::Range(1, 100000));
    v("seed", seed);
  }
};

struct BayesOptTrial {
  int layers = 0;
  int neurons = 0;
  double objective = 0.0;
  double expected_improvement = 0.0;  // 0 for the initial points
  bool initial = false;
};

// Minimises objective(layers, neurons); returns the trials in the order they ran.
std::vector<BayesOptTrial> bayesianOptimise(const BayesOptOptions& options,
                                            const std::function<double(int layers, int neurons)>& objective);

}  // namespace cairn::markers
