#include "calib/heldout.h"

#include <algorithm>
#include <cmath>

namespace cairn::calib {
namespace {

// Huber's rho for a residual in standard deviations, times two (a square below the corner).
double huber2(double u, double corner) {
  const double a = std::abs(u);
  return a <= corner ? a * a : 2.0 * corner * a - corner * corner;
}

}  // namespace

std::vector<double> windowCosts(const ModelState& model, const Predictor& predictor, const std::vector<Window>& windows,
                                const std::array<double, kNumComponents>& sigma, double huber_sigmas) {
  const std::vector<WindowResidual> residuals = computeResiduals(model, predictor, windows);
  std::vector<double> out;
  out.reserve(residuals.size());
  for (const WindowResidual& r : residuals) {
    double cost = 0.0;
    for (int c = r.translation_constrained ? 0 : kHeading; c < 3; ++c) cost += huber2(r.odometry[c] / sigma[c], huber_sigmas);
    if (r.has_gyro) cost += huber2(r.gyro_rad / sigma[kGyro], huber_sigmas);
    out.push_back(cost);
  }
  return out;
}

PairedComparison comparePaired(const std::vector<double>& with, const std::vector<double>& without) {
  PairedComparison out;
  double sum_with = 0.0, sum_without = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < with.size() && i < without.size(); ++i) {
    const double d = without[i] - with[i];
    if (std::abs(d) <= 1e-12 * std::max(1.0, without[i])) continue;  // untouched by the change
    ++out.windows;
    sum_with += with[i];
    sum_without += without[i];
    out.gain += d;
    sum2 += d * d;
  }
  if (out.windows == 0) return out;
  const double n = out.windows;
  out.improvement = sum_without > 0 ? 1.0 - sum_with / sum_without : 0.0;
  if (n < 2) return out;
  const double mean = out.gain / n;
  const double variance = std::max(sum2 / n - mean * mean, 0.0) * n / (n - 1.0);
  out.t = variance > 0 ? mean / std::sqrt(variance / n) : (mean > 0 ? 1e9 : (mean < 0 ? -1e9 : 0.0));
  return out;
}

double heldoutZ(double gain, int parameters) {
  const double k = std::max(parameters, 1);
  return (gain + k) / (2.0 * std::sqrt(k));
}

}  // namespace cairn::calib
