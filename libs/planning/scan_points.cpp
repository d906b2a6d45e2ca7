#include "planning/scan_points.h"

#include <cmath>

namespace cairn::planning {

std::vector<Eigen::Vector2d> scanPoints(const LaserScan& scan, const Pose2& T_base_laser, double max_range_m) {
  std::vector<Eigen::Vector2d> points;
  const size_t n = std::min(scan.ranges_m.size(), scan.angles_rad.size());
  for (size_t i = 0; i < n; ++i) {
    if (!scan.isValid(i) || scan.ranges_m[i] > max_range_m || !std::isfinite(scan.angles_rad[i])) continue;
    const double r = scan.ranges_m[i], a = scan.angles_rad[i];
    points.push_back(T_base_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
  }
  return points;
}

}  // namespace cairn::planning
