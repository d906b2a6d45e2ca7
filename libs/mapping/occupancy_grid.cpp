#include "mapping/occupancy_grid.h"

#include <cmath>
#include <limits>

namespace cairn::mapping {
namespace {

struct Box {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = -Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  void extend(const Eigen::Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.x() <= max.x()); }
};

// The map-frame box of a submap's known cells.
Box knownBox(const Submap& submap, const Pose2& T_map_submap) {
  Box box;
  Eigen::Array2i lo, hi;
  const ProbabilityGrid& grid = submap.grid();
  if (!grid.knownBounds(&lo, &hi)) return box;
  const Eigen::Vector2d origin = grid.origin();
  const double r = grid.resolution();
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(lo.x(), lo.y()), Eigen::Vector2d(hi.x() + 1, lo.y()),
                                        Eigen::Vector2d(lo.x(), hi.y() + 1), Eigen::Vector2d(hi.x() + 1, hi.y() + 1)}) {
    box.extend(T_map_submap * (origin + corner * r));
  }
  return box;
}

}  // namespace

OccupancyGrid renderOccupancyGrid(const std::vector<std::shared_ptr<const Submap>>& submaps,
                                  const std::vector<Pose2>& T_map_submap, double resolution_m) {
  OccupancyGrid map;
  map.resolution_m = resolution_m;
  std::vector<Box> boxes;
  Box all;
  for (size_t s = 0; s < submaps.size(); ++s) {
    boxes.push_back(knownBox(*submaps[s], T_map_submap[s]));
    if (!boxes.back().empty()) {
      all.extend(boxes.back().min);
      all.extend(boxes.back().max);
    }
  }
  if (all.empty()) return map;
  map.T_map_origin = Pose2(all.min.x(), all.min.y(), 0.0);
  map.width = static_cast<int>(std::ceil((all.max.x() - all.min.x()) / resolution_m)) + 1;
  map.height = static_cast<int>(std::ceil((all.max.y() - all.min.y()) / resolution_m)) + 1;
  std::vector<float> log_odds(static_cast<size_t>(map.width) * map.height, 0.f);
  std::vector<uint8_t> known(log_odds.size(), 0);
  for (size_t s = 0; s < submaps.size(); ++s) {
    if (boxes[s].empty()) continue;
    const ProbabilityGrid& grid = submaps[s]->grid();
    // The rotation once per submap, not per cell (Pose2 * p computes its sine and cosine).
    const Pose2 T_submap_map = T_map_submap[s].inverse();
    const Eigen::Matrix2d R_submap_map = T_submap_map.rotation();
    const Eigen::Vector2d t_submap_map = T_submap_map.translation();
    const int x0 = static_cast<int>((boxes[s].min.x() - all.min.x()) / resolution_m);
    const int y0 = static_cast<int>((boxes[s].min.y() - all.min.y()) / resolution_m);
    const int x1 = std::min(map.width - 1, static_cast<int>((boxes[s].max.x() - all.min.x()) / resolution_m));
    const int y1 = std::min(map.height - 1, static_cast<int>((boxes[s].max.y() - all.min.y()) / resolution_m));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d center_map = all.min + (Eigen::Vector2d(x, y) + Eigen::Vector2d::Constant(0.5)) * resolution_m;
        const Eigen::Array2i cell = grid.cellIndex((t_submap_map + R_submap_map * center_map).cast<float>());
        if (!grid.isKnown(cell)) continue;
        const float p = grid.probability(cell);
        const size_t index = static_cast<size_t>(y) * map.width + x;
        log_odds[index] += std::log(p / (1.f - p));
        known[index] = 1;
      }
    }
  }
  map.cells.assign(log_odds.size(), -1);
  for (size_t i = 0; i < log_odds.size(); ++i) {
    if (!known[i]) continue;
    const float p = 1.f / (1.f + std::exp(-log_odds[i]));
    map.cells[i] = static_cast<int8_t>(std::lround(100.f * p));
  }
  return map;
}

}  // namespace cairn::mapping
