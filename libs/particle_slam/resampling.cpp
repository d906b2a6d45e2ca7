#include "particle_slam/resampling.h"

#include <numeric>

namespace cairn::particle_slam {

double effectiveSampleSize(const std::vector<double>& w) {
  double sum_sq = 0.0;
  for (double x : w) sum_sq += x * x;
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

std::vector<int> lowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng) {
  const int n = static_cast<int>(weights.size());
  std::vector<int> parents;
  if (n == 0) return parents;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  parents.reserve(static_cast<size_t>(n));
  if (!(total > 0.0)) {  // degenerate weights: keep everyone
    for (int i = 0; i < n; ++i) parents.push_back(i);
    return parents;
  }
  const double step = total / n;
  const double r = std::uniform_real_distribution<double>(0.0, step)(rng);
  double cumulative = weights[0];
  int i = 0;
  for (int m = 0; m < n; ++m) {
    const double u = r + m * step;
    while (u > cumulative && i < n - 1) cumulative += weights[static_cast<size_t>(++i)];
    parents.push_back(i);
  }
  return parents;
}

}  // namespace cairn::particle_slam
