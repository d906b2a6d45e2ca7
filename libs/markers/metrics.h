#pragma once

// Regression metrics of one output: MAE, RMSE, NRMSE (RMSE over the truth's range) and
// R² (1 - SSE / SST). Angles use wrapped differences. A pose's three components together.

#include <vector>

#include "core/pose2.h"

namespace cairn::markers {

struct RegressionMetrics {
  double mae = 0.0;
  double rmse = 0.0;
  double nrmse = 0.0;
  double r2 = 0.0;
  int n = 0;
};

RegressionMetrics regressionMetrics(const std::vector<double>& truth, const std::vector<double>& predicted,
                                    bool angular = false);

struct PoseMetrics {
  RegressionMetrics x, y, yaw;
  // x and y MAE in metres plus 0.1 m per radian of yaw MAE: what the searches minimise.
  double objective() const { return x.mae + y.mae + 0.1 * yaw.mae; }
};
PoseMetrics poseMetrics(const std::vector<Pose2>& truth, const std::vector<Pose2>& predicted);

}  // namespace cairn::markers
