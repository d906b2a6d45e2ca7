#pragma once

// Relating residuals to their candidate causes: a straight-line fit of each residual
// component against each cause per window (slope and R^2), and the time shift between
// the odometry and SLAM yaw rates by cross-correlation.

#include <string>
#include <vector>

#include "calib/estimator.h"

namespace cairn::calib {

struct CauseRelation {
  std::string residual;  // componentName()
  std::string cause;
  double slope = 0.0;
  double r2 = 0.0;
  int count = 0;
};

// The value of a named cause for a window; causeNames() lists them.
std::vector<std::string> causeNames();
double causeValue(const Window& window, const std::string& cause);
double residualValue(const WindowResidual& residual, int component);

std::vector<CauseRelation> relateToCauses(const std::vector<Window>& windows,
                                          const std::vector<WindowResidual>& residuals);

struct LagEstimate {
  double lag_s = 0.0;  // SLAM yaw rate(t) best matches the odometry yaw rate(t - lag)
  double correlation = 0.0;
  bool valid = false;
};
// Searches |lag| <= max_lag_s on a uniform grid of step_s.
LagEstimate yawRateLag(const std::vector<TimedPose>& reference, const WheelTrack& wheels, double track_width_m,
                       double max_lag_s = 0.3, double step_s = 0.005);

}  // namespace cairn::calib
