#include "markers/metrics.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace cairn::markers {

RegressionMetrics regressionMetrics(const std::vector<double>& truth, const std::vector<double>& predicted, bool angular) {
  RegressionMetrics m;
  m.n = static_cast<int>(std::min(truth.size(), predicted.size()));
  if (m.n == 0) return m;
  double mean = 0.0, abs_sum = 0.0, sq_sum = 0.0;
  for (int i = 0; i < m.n; ++i) mean += truth[static_cast<size_t>(i)];
  mean /= m.n;
  double sst = 0.0, lo = truth[0], hi = truth[0];
  for (int i = 0; i < m.n; ++i) {
    const double t = truth[static_cast<size_t>(i)], p = predicted[static_cast<size_t>(i)];
    const double e = angular ? angleDiff(p, t) : p - t;
    const double d = angular ? angleDiff(t, mean) : t - mean;
    abs_sum += std::abs(e);
    sq_sum += e * e;
    sst += d * d;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  m.mae = abs_sum / m.n;
  m.rmse = std::sqrt(sq_sum / m.n);
  m.nrmse = hi > lo ? m.rmse / (hi - lo) : 0.0;
  m.r2 = sst > 0.0 ? 1.0 - sq_sum / sst : 0.0;
  return m;
}

PoseMetrics poseMetrics(const std::vector<Pose2>& truth, const std::vector<Pose2>& predicted) {
  std::vector<double> tx, ty, tyaw, px, py, pyaw;
  for (size_t i = 0; i < truth.size() && i < predicted.size(); ++i) {
    tx.push_back(truth[i].x());
    ty.push_back(truth[i].y());
    tyaw.push_back(truth[i].yaw());
    px.push_back(predicted[i].x());
    py.push_back(predicted[i].y());
    pyaw.push_back(predicted[i].yaw());
  }
  return {regressionMetrics(tx, px), regressionMetrics(ty, py), regressionMetrics(tyaw, pyaw, true)};
}

}  // namespace cairn::markers
