#include "mapping/search_window.h"

#include <algorithm>
#include <cmath>

namespace cairn::mapping {

SearchWindow makeSearchWindow(double linear_window_m, double angular_window_rad, const PointCloud& points,
                              double resolution_m, double step_range_m) {
  float max_range = 0.f;
  for (const auto& p : points) max_range = std::max(max_range, p.norm());
  const double farthest = step_range_m > 0.0 ? std::min<double>(max_range, step_range_m) : max_range;
  const double range = std::max<double>(farthest, resolution_m);
  constexpr double kSafetyMargin = 1.0 - 1e-3;
  SearchWindow window;
  window.angular_step_rad =
      kSafetyMargin * std::acos(std::max(-1.0, 1.0 - resolution_m * resolution_m / (2.0 * range * range)));
  window.num_angular_steps = static_cast<int>(std::ceil(angular_window_rad / window.angular_step_rad));
  window.linear_bound = static_cast<int>(std::ceil(linear_window_m / resolution_m));
  return window;
}

std::vector<DiscreteScan> discretizeScans(const ProbabilityGrid& grid, const PointCloud& points_node,
                                          const Pose2& initial_T_grid_node, const SearchWindow& window) {
  std::vector<DiscreteScan> scans(window.numScans());
  for (int k = 0; k < window.numScans(); ++k) {
    const Pose2 T_grid_node(initial_T_grid_node.translation(), initial_T_grid_node.yaw() + window.angleOf(k));
    const PointCloud points_grid = transformPoints(points_node, T_grid_node);
    scans[k].reserve(points_grid.size());
    for (const auto& p : points_grid) scans[k].push_back(grid.cellIndex(p));
  }
  return scans;
}

Pose2 candidatePose(const Pose2& initial_T_grid_node, const SearchWindow& window, int scan_index, int x_offset,
                    int y_offset, double resolution_m) {
  return Pose2(initial_T_grid_node.x() + x_offset * resolution_m, initial_T_grid_node.y() + y_offset * resolution_m,
               initial_T_grid_node.yaw() + window.angleOf(scan_index));
}

}  // namespace cairn::mapping
