#pragma once

// Held-out comparisons of two models window by window. A sum over every held-out window
// hides a local effect (a slip region moves a handful of windows, not 5 % of the sum) and a
// relative figure hides how noisy it is; both judgements here are paired per window, over
// the windows whose prediction the difference between the models touches, in standard
// errors of the mean difference.

#include <array>
#include <vector>

#include "calib/estimator.h"

namespace cairn::calib {

// Each window's residual in units of `sigma` per component (forward, lateral, heading,
// gyro), squared and summed, each component capped Huber-like beyond huber_sigmas so that
// a SLAM glitch cannot outvote every other window.
std::vector<double> windowCosts(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows,
                                const std::array<double, kNumComponents>& sigma, double huber_sigmas = 3.0);

struct PairedComparison {
  int windows = 0;           // windows whose cost the change moves
  double improvement = 0.0;  // 1 - sum(with) / sum(without) over those windows
  double z = 0.0;            // mean(without - with) over them in standard errors; > 0: `with` is better
};
// `with` and `without` are the same windows' costs under two models.
PairedComparison comparePaired(const std::vector<double>& with, const std::vector<double>& without);

}  // namespace cairn::calib
