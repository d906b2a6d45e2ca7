#include "planning/segment_raster.h"

#include <algorithm>
#include <cmath>

namespace cairn::planning {

OccupancyGrid rasterizeSegments(const std::vector<Segment2>& segments, double resolution_m, double margin_m) {
  OccupancyGrid grid;
  grid.resolution_m = resolution_m;
  if (segments.empty()) return grid;
  Eigen::Vector2d lo = segments.front().first, hi = lo;
  for (const auto& [a, b] : segments) {
    lo = lo.cwiseMin(a).cwiseMin(b);
    hi = hi.cwiseMax(a).cwiseMax(b);
  }
  lo.array() -= margin_m;
  hi.array() += margin_m;
  grid.origin_x_m = lo.x();
  grid.origin_y_m = lo.y();
  grid.width = static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution_m));
  grid.height = static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution_m));
  grid.cells.assign(static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height), 0);
  for (const auto& [a, b] : segments) {
    // Quarter-cell steps mark every cell the segment crosses.
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * resolution_m))));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d c = (a + (b - a) * (static_cast<double>(i) / n) - lo) / resolution_m;
      const int ix = std::clamp(static_cast<int>(c.x()), 0, grid.width - 1);
      const int iy = std::clamp(static_cast<int>(c.y()), 0, grid.height - 1);
      grid.cells[static_cast<size_t>(iy * grid.width + ix)] = 100;
    }
  }
  return grid;
}

}  // namespace cairn::planning
