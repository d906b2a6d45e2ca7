#include "mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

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

// The map-frame box of a submap's known cells lo..hi (grid indices).
Box knownBox(const Submap& submap, const Eigen::Array2i& lo, const Eigen::Array2i& hi, const Pose2& T_map_submap) {
  Box box;
  const ProbabilityGrid& grid = submap.grid();
  const Eigen::Vector2d origin = grid.origin();
  const double r = grid.resolution();
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(lo.x(), lo.y()), Eigen::Vector2d(hi.x() + 1, lo.y()),
                                        Eigen::Vector2d(lo.x(), hi.y() + 1), Eigen::Vector2d(hi.x() + 1, hi.y() + 1)}) {
    box.extend(T_map_submap * (origin + corner * r));
  }
  return box;
}

Box knownBox(const Submap& submap, const Pose2& T_map_submap) {
  Eigen::Array2i lo, hi;
  if (!submap.grid().knownBounds(&lo, &hi)) return Box();
  return knownBox(submap, lo, hi, T_map_submap);
}

// The map layout of the union of the submaps' boxes.
struct Layout {
  Eigen::Vector2d min;
  int width = 0;
  int height = 0;
};

// The layout of the union of `boxes`, also set as `map`'s origin and size; none when every
// box is empty.
std::optional<Layout> layoutOf(const std::vector<Box>& boxes, double resolution_m, OccupancyGrid& map) {
  Box all;
  for (const Box& box : boxes) {
    if (box.empty()) continue;
    all.extend(box.min);
    all.extend(box.max);
  }
  if (all.empty()) return std::nullopt;
  Layout layout;
  layout.min = all.min;
  layout.width = static_cast<int>(std::ceil((all.max.x() - all.min.x()) / resolution_m)) + 1;
  layout.height = static_cast<int>(std::ceil((all.max.y() - all.min.y()) / resolution_m)) + 1;
  map.origin_x_m = layout.min.x();
  map.origin_y_m = layout.min.y();
  map.width = layout.width;
  map.height = layout.height;
  return layout;
}

// Adds one submap's log-odds to the cells under its box.
void accumulate(const Submap& submap, const Pose2& T_map_submap, const Box& box, const Layout& layout,
                double resolution_m, std::vector<float>& log_odds, std::vector<uint8_t>& known) {
  if (box.empty()) return;
  const ProbabilityGrid& grid = submap.grid();
  // The rotation once per submap, not per cell (Pose2 * p computes its sine and cosine).
  const Pose2 T_submap_map = T_map_submap.inverse();
  const Eigen::Matrix2d R_submap_map = T_submap_map.rotation();
  const Eigen::Vector2d t_submap_map = T_submap_map.translation();
  const int x0 = static_cast<int>((box.min.x() - layout.min.x()) / resolution_m);
  const int y0 = static_cast<int>((box.min.y() - layout.min.y()) / resolution_m);
  const int x1 = std::min(layout.width - 1, static_cast<int>((box.max.x() - layout.min.x()) / resolution_m));
  const int y1 = std::min(layout.height - 1, static_cast<int>((box.max.y() - layout.min.y()) / resolution_m));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d center_map = layout.min + (Eigen::Vector2d(x, y) + Eigen::Vector2d::Constant(0.5)) * resolution_m;
      const Eigen::Array2i cell = grid.cellIndex((t_submap_map + R_submap_map * center_map).cast<float>());
      if (!grid.isKnown(cell)) continue;
      const float p = grid.probability(cell);
      const size_t index = static_cast<size_t>(y) * layout.width + x;
      log_odds[index] += std::log(p / (1.f - p));
      known[index] = 1;
    }
  }
}

void toCells(const std::vector<float>& log_odds, const std::vector<uint8_t>& known, OccupancyGrid& map) {
  map.cells.assign(log_odds.size(), -1);
  for (size_t i = 0; i < log_odds.size(); ++i) {
    if (!known[i]) continue;
    const float p = 1.f / (1.f + std::exp(-log_odds[i]));
    map.cells[i] = static_cast<int8_t>(std::lround(100.f * p));
  }
}

bool samePose(const Pose2& a, const Pose2& b) {
  const double pa[3] = {a.x(), a.y(), a.yaw()};
  const double pb[3] = {b.x(), b.y(), b.yaw()};
  return std::memcmp(pa, pb, sizeof(pa)) == 0;
}

bool sameVector(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::memcmp(a.data(), b.data(), 2 * sizeof(double)) == 0;
}

}  // namespace

OccupancyGrid renderOccupancyGrid(const std::vector<std::shared_ptr<const Submap>>& submaps,
                                  const std::vector<Pose2>& T_map_submap, double resolution_m) {
  OccupancyGrid map;
  map.resolution_m = resolution_m;
  std::vector<Box> boxes;
  for (size_t s = 0; s < submaps.size(); ++s) boxes.push_back(knownBox(*submaps[s], T_map_submap[s]));
  const std::optional<Layout> found = layoutOf(boxes, resolution_m, map);
  if (!found) return map;
  const Layout& layout = *found;
  std::vector<float> log_odds(static_cast<size_t>(map.width) * map.height, 0.f);
  std::vector<uint8_t> known(log_odds.size(), 0);
  for (size_t s = 0; s < submaps.size(); ++s) {
    accumulate(*submaps[s], T_map_submap[s], boxes[s], layout, resolution_m, log_odds, known);
  }
  toCells(log_odds, known, map);
  return map;
}

int IncrementalOccupancyRenderer::numCachedSubmaps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(cached_submaps_.size());
}

OccupancyGrid IncrementalOccupancyRenderer::render(const std::vector<std::shared_ptr<const Submap>>& submaps,
                                                   const std::vector<Pose2>& T_map_submap) {
  std::lock_guard<std::mutex> lock(mutex_);
  OccupancyGrid map;
  map.resolution_m = resolution_m_;
  // Boxes as in renderOccupancyGrid; a finished submap's known cells are looked up once.
  std::vector<Box> boxes;
  for (size_t s = 0; s < submaps.size(); ++s) {
    const Submap& submap = *submaps[s];
    if (submap.finished()) {
      if (s >= finished_bounds_.size() || finished_bounds_[s].submap != submaps[s]) {
        finished_bounds_.resize(s);
        FinishedBounds bounds{submaps[s], false, Eigen::Array2i::Zero(), Eigen::Array2i::Zero()};
        bounds.known = submap.grid().knownBounds(&bounds.lo, &bounds.hi);
        finished_bounds_.push_back(bounds);
      }
      const FinishedBounds& bounds = finished_bounds_[s];
      boxes.push_back(bounds.known ? knownBox(submap, bounds.lo, bounds.hi, T_map_submap[s]) : Box());
    } else {
      if (s < finished_bounds_.size()) finished_bounds_.resize(s);
      boxes.push_back(knownBox(submap, T_map_submap[s]));
    }
  }
  const std::optional<Layout> found = layoutOf(boxes, resolution_m_, map);
  if (!found) return map;
  const Layout& layout = *found;

  // Keep the cache only if every cached submap is still there, unmoved, and the cell
  // centres are the same (same lower-left corner; the map only grew up and right).
  bool keep = cached_submaps_.size() <= submaps.size() && sameVector(cached_min_, layout.min) &&
              layout.width >= cached_width_ && layout.height >= cached_height_;
  for (size_t s = 0; keep && s < cached_submaps_.size(); ++s) {
    keep = cached_submaps_[s] == submaps[s] && samePose(cached_poses_[s], T_map_submap[s]);
  }
  const size_t num_cells = static_cast<size_t>(layout.width) * layout.height;
  if (!keep) {
    cached_submaps_.clear();
    cached_poses_.clear();
    cached_log_odds_.assign(num_cells, 0.f);
    cached_known_.assign(num_cells, 0);
  } else if (layout.width != cached_width_ || layout.height != cached_height_) {
    std::vector<float> log_odds(num_cells, 0.f);
    std::vector<uint8_t> known(num_cells, 0);
    for (int y = 0; y < cached_height_; ++y) {
      const size_t from = static_cast<size_t>(y) * cached_width_;
      const size_t to = static_cast<size_t>(y) * layout.width;
      std::copy_n(cached_log_odds_.begin() + from, cached_width_, log_odds.begin() + to);
      std::copy_n(cached_known_.begin() + from, cached_width_, known.begin() + to);
    }
    cached_log_odds_.swap(log_odds);
    cached_known_.swap(known);
  }
  cached_min_ = layout.min;
  cached_width_ = layout.width;
  cached_height_ = layout.height;
  // Extend the cache by the finished submaps that follow it.
  size_t s = cached_submaps_.size();
  for (; s < submaps.size() && submaps[s]->finished(); ++s) {
    accumulate(*submaps[s], T_map_submap[s], boxes[s], layout, resolution_m_, cached_log_odds_, cached_known_);
    cached_submaps_.push_back(submaps[s]);
    cached_poses_.push_back(T_map_submap[s]);
  }
  if (s == submaps.size()) {
    toCells(cached_log_odds_, cached_known_, map);
    return map;
  }
  std::vector<float> log_odds = cached_log_odds_;
  std::vector<uint8_t> known = cached_known_;
  for (; s < submaps.size(); ++s) {
    accumulate(*submaps[s], T_map_submap[s], boxes[s], layout, resolution_m_, log_odds, known);
  }
  toCells(log_odds, known, map);
  return map;
}

}  // namespace cairn::mapping
