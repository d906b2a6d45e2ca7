#pragma once

// Regression metrics of one output: MAE, RMSE, NRMSE (RMSE over the truth's range) and
// R² (1 - SSE / SST). Angles use wrapped differences.

#include <vector>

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

}  // namespace cairn::markers
