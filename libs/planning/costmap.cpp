#include "planning/costmap.h"

#include <algorithm>
#include <cmath>

namespace cairn::planning {

Costmap::Costmap(const OccupancyGrid& grid, const CostmapOptions& options)
    : width_(grid.width),
      height_(grid.height),
      resolution_(grid.resolution_m),
      origin_(grid.origin_x_m, grid.origin_y_m) {
  if (grid.empty()) {
    width_ = height_ = 0;
    return;
  }
  costs_.assign(grid.cells.size(), kFree);
  const bool unknown_lethal = options.unknown_policy == "lethal";
  for (size_t i = 0; i < grid.cells.size(); ++i) {
    const int8_t c = grid.cells[i];
    if (c >= options.occupied_threshold || (c < 0 && unknown_lethal)) costs_[i] = kLethal;
  }
  buildKernel(options);
  // Only lethal cells next to a non-lethal one can raise any cost.
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      if (isBoundaryLethal(ix, iy)) inflateFrom(ix, iy);
    }
  }
}

void Costmap::buildKernel(const CostmapOptions& options) {
  const int reach = static_cast<int>(std::ceil(options.inflation_radius_m / resolution_));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double d = resolution_ * std::hypot(dx, dy);
      if ((dx == 0 && dy == 0) || d > options.inflation_radius_m) continue;
      uint8_t cost = kInscribed;
      if (d > options.robot_radius_m) {
        const double band = kMaxBand * std::exp(-options.cost_scaling_per_m * (d - options.robot_radius_m));
        cost = static_cast<uint8_t>(std::clamp(band, 1.0, static_cast<double>(kMaxBand)));
      }
      kernel_.push_back({dx, dy, cost});
    }
  }
}

bool Costmap::isBoundaryLethal(int ix, int iy) const {
  if (cost(ix, iy) != kLethal) return false;
  for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
    const int nx = ix + dx, ny = iy + dy;
    if (nx >= 0 && ny >= 0 && nx < width_ && ny < height_ && cost(nx, ny) != kLethal) return true;
  }
  return false;
}

void Costmap::inflateFrom(int ix, int iy) {
  for (const KernelCell& k : kernel_) {
    const int nx = ix + k.dx, ny = iy + k.dy;
    if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
    uint8_t& c = costs_[index(nx, ny)];
    if (c != kLethal && c < k.cost) c = k.cost;
  }
}

void Costmap::addObstacles(const std::vector<Eigen::Vector2d>& points_map) {
  for (const Eigen::Vector2d& p : points_map) {
    int ix = 0, iy = 0;
    if (!toCell(p, &ix, &iy)) continue;
    costs_[index(ix, iy)] = kLethal;
    inflateFrom(ix, iy);
  }
}

bool Costmap::inside(const Eigen::Vector2d& p_map) const {
  int ix = 0, iy = 0;
  return toCell(p_map, &ix, &iy);
}

bool Costmap::toCell(const Eigen::Vector2d& p_map, int* ix, int* iy) const {
  if (empty() || !p_map.allFinite()) return false;
  const Eigen::Vector2d c = (p_map - origin_) / resolution_;
  if (c.x() < 0.0 || c.y() < 0.0 || c.x() >= width_ || c.y() >= height_) return false;
  *ix = static_cast<int>(c.x());
  *iy = static_cast<int>(c.y());
  return true;
}

Eigen::Vector2d Costmap::cellCenter(int ix, int iy) const {
  return origin_ + resolution_ * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

uint8_t Costmap::costAt(const Eigen::Vector2d& p_map) const {
  int ix = 0, iy = 0;
  return toCell(p_map, &ix, &iy) ? cost(ix, iy) : kLethal;
}

uint8_t Costmap::maxCostOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * resolution_))));
  uint8_t worst = 0;
  for (int i = 0; i <= steps && worst < kLethal; ++i) {
    worst = std::max(worst, costAt(a + (b - a) * (static_cast<double>(i) / steps)));
  }
  return worst;
}

}  // namespace cairn::planning
