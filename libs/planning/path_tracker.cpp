#include "planning/path_tracker.h"

#include <algorithm>
#include <limits>

#include "planning/path_smoothing.h"

namespace cairn::planning {
namespace {

constexpr double kSearchWindowM = 2.0;

}  // namespace

PathTracker::PathTracker(const Path2& path, double step_m) : points_(densifyPath(path, step_m)) {
  s_.resize(points_.size(), 0.0);
  for (size_t i = 1; i < points_.size(); ++i) s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
}

void PathTracker::update(const Eigen::Vector2d& p_map) {
  if (points_.empty()) return;
  double best = std::numeric_limits<double>::infinity();
  size_t best_i = closest_;
  for (size_t i = closest_; i < points_.size() && s_[i] - s_[closest_] <= kSearchWindowM; ++i) {
    const double d = (points_[i] - p_map).squaredNorm();
    if (d < best) {
      best = d;
      best_i = i;
    }
  }
  closest_ = best_i;
  deviation_ = distanceToPath({points_[closest_ == 0 ? 0 : closest_ - 1], points_[closest_],
                               points_[std::min(closest_ + 1, points_.size() - 1)]},
                              p_map);
}

Eigen::Vector2d PathTracker::lookahead(double distance_m) const {
  const double target = s_[closest_] + distance_m;
  const auto it = std::lower_bound(s_.begin() + static_cast<std::ptrdiff_t>(closest_), s_.end(), target);
  return it == s_.end() ? points_.back() : points_[static_cast<size_t>(it - s_.begin())];
}

bool PathTracker::blocked(const Costmap& costmap, double horizon_m) const {
  for (size_t i = closest_; i < points_.size() && s_[i] - s_[closest_] <= horizon_m; ++i) {
    if (costmap.costAt(points_[i]) >= Costmap::kInscribed) return true;
  }
  return false;
}

double distanceToPath(const Path2& path, const Eigen::Vector2d& p) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double best = (path.front() - p).norm();
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - path[i - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (path[i - 1] + t * d - p).norm());
  }
  return best;
}

}  // namespace cairn::planning
