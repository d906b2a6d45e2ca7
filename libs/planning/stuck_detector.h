#pragma once

#include <deque>
#include <utility>

#include "planning/potential_field_options.h"

namespace cairn::planning {

// Stuck: the remaining path length has not shrunk by min_progress_m within window_s
// (a local minimum, or oscillation in a narrow passage).
class StuckDetector {
 public:
  explicit StuckDetector(const StuckOptions& options) : options_(options) {}
  // Feeds the remaining distance at time t; true when stuck (then starts a new window).
  bool update(double t_s, double remaining_m);
  void reset() { history_.clear(); }

 private:
  StuckOptions options_;
  std::deque<std::pair<double, double>> history_;  // (t, remaining)
};

}  // namespace cairn::planning
