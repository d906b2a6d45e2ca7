#pragma once

// Held-out comparisons of two models window by window. A sum over every held-out window
// hides a local effect (a slip region moves a handful of windows, not 5 % of the sum) and a
// relative figure hides how noisy it is; the judgements here are paired per window, over
// the windows whose prediction the difference between the models touches.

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
  double gain = 0.0;         // sum(without) - sum(with)
  double t = 0.0;            // mean(without - with) over them in standard errors; > 0: `with` is better
};
// `with` and `without` are the same windows' costs under two models.
PairedComparison comparePaired(const std::vector<double>& with, const std::vector<double>& without);

// An effect of k parameters fitted on other data explains held-out residuals (costs in
// units of their standard deviations) by `gain`; with no effect there, the gain would be
// about -k +- 2 sqrt(k) (what fitting noise costs on fresh data). The gain in standard
// deviations of that null: (gain + k) / (2 sqrt(k)). It weighs every window by what it
// shows, so an effect that acts on few windows (a slip region, the turns of a track width)
// is judged on them.
double heldoutZ(double gain, int parameters);

}  // namespace cairn::calib
