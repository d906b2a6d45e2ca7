#include "planning/stuck_detector.h"

namespace cairn::planning {

bool StuckDetector::update(double t_s, double remaining_m) {
  if (!history_.empty() && t_s < history_.back().first) history_.clear();  // time went back
  history_.emplace_back(t_s, remaining_m);
  while (history_.size() > 1 && t_s - history_[1].first >= options_.window_s) history_.pop_front();
  const auto& [t0, remaining0] = history_.front();
  if (t_s - t0 < options_.window_s) return false;
  if (remaining0 - remaining_m >= options_.min_progress_m) return false;
  history_.clear();
  return true;
}

}  // namespace cairn::planning
