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

// Residual structure a model leaves: a residual component that still follows a cause, by
// a straight line of R^2 >= min_r2 that is also min_t standard errors from flat. Such a
// relation after the last pass is something the model still lacks; closest_effect is the
// library effect that, forced into the model, removes most of it (empty: none does).
struct Lack {
  CauseRelation relation;
  double t = 0.0;  // the slope in standard errors
  std::string closest_effect;
  double r2_with_closest = 0.0;
  std::string text;  // in words, for the report
};
std::vector<Lack> strongRelations(const std::vector<CauseRelation>& relations, double min_r2 = 0.2, double min_t = 5.0);
// The slope's t statistic of a relation.
double slopeT(const CauseRelation& relation);

struct LagEstimate {
  double lag_s = 0.0;  // SLAM yaw rate(t) best matches the odometry yaw rate(t - lag)
  double correlation = 0.0;
  bool valid = false;
};
// Searches |lag| <= max_lag_s on a uniform grid of step_s.
LagEstimate yawRateLag(const std::vector<TimedPose>& reference, const WheelTrack& wheels, double track_width_m,
                       double max_lag_s = 0.3, double step_s = 0.005);

}  // namespace cairn::calib
