#pragma once

#include "planning/costmap.h"
#include "planning/global_planner.h"

namespace cairn::planning {

// A path being followed: densified, with the robot's progress along it. Progress only
// moves forward (within a search window), so a path that doubles back is followed in order.
class PathTracker {
 public:
  PathTracker() = default;
  explicit PathTracker(const Path2& path, double step_m = 0.05);

  bool empty() const { return points_.empty(); }
  const Path2& points() const { return points_; }
  const Eigen::Vector2d& goal() const { return points_.back(); }

  // Moves progress to the closest point ahead of the current one.
  void update(const Eigen::Vector2d& p_map);
  double deviation() const { return deviation_; }
  double remaining() const { return s_.empty() ? 0.0 : s_.back() - s_[closest_]; }
  // The point distance_m ahead of the closest one (the goal beyond the end).
  Eigen::Vector2d lookahead(double distance_m) const;
  // True if a point in the next horizon_m of path is in collision (cost >= inscribed).
  bool blocked(const Costmap& costmap, double horizon_m) const;

 private:
  Path2 points_;
  std::vector<double> s_;  // arc length at each point
  size_t closest_ = 0;
  double deviation_ = 0.0;
};

// Distance from p to the nearest segment of a polyline (infinity for an empty one).
double distanceToPath(const Path2& path, const Eigen::Vector2d& p);

}  // namespace cairn::planning
