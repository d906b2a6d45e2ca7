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

// Map cells [x0, x1] x [y0, y1] of a layout, inclusive; empty when x1 < x0 or y1 < y0.
struct CellRange {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
  bool empty() const { return x1 < x0 || y1 < y0; }
};

// The map cells under a submap's box.
CellRange cellsUnder(const Box& box, const Layout& layout, double resolution_m) {
  if (box.empty()) return {};
  return {static_cast<int>((box.min.x() - layout.min.x()) / resolution_m),
          static_cast<int>((box.min.y() - layout.min.y()) / resolution_m),
          std::min(layout.width - 1, static_cast<int>((box.max.x() - layout.min.x()) / resolution_m)),
          std::min(layout.height - 1, static_cast<int>((box.max.y() - layout.min.y()) / resolution_m))};
}

// Adds one submap's log-odds to the cells under its box that lie in `window`; log_odds and
// known hold the window's cells only (row-major, window.width() per row).
void accumulate(const Submap& submap, const Pose2& T_map_submap, const Box& box, const Layout& layout,
                double resolution_m, const CellRange& window, std::vector<float>& log_odds,
                std::vector<uint8_t>& known) {
  if (box.empty()) return;
  const ProbabilityGrid& grid = submap.grid();
  // The rotation once per submap, not per cell (Pose2 * p computes its sine and cosine).
  const Pose2 T_submap_map = T_map_submap.inverse();
  const Eigen::Matrix2d R_submap_map = T_submap_map.rotation();
  const Eigen::Vector2d t_submap_map = T_submap_map.translation();
  const CellRange under = cellsUnder(box, layout, resolution_m);
  const int x0 = std::max(under.x0, window.x0), x1 = std::min(under.x1, window.x1);
  const int y0 = std::max(under.y0, window.y0), y1 = std::min(under.y1, window.y1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d center_map = layout.min + (Eigen::Vector2d(x, y) + Eigen::Vector2d::Constant(0.5)) * resolution_m;
      const Eigen::Array2i cell = grid.cellIndex((t_submap_map + R_submap_map * center_map).cast<float>());
      if (!grid.isKnown(cell)) continue;
      const float p = grid.probability(cell);
      const size_t index = static_cast<size_t>(y - window.y0) * window.width() + (x - window.x0);
      log_odds[index] += std::log(p / (1.f - p));
      known[index] = 1;
    }
  }
}

int8_t toCell(float log_odds) {
  const float p = 1.f / (1.f + std::exp(-log_odds));
  return static_cast<int8_t>(std::lround(100.f * p));
}

void toCells(const std::vector<float>& log_odds, const std::vector<uint8_t>& known, OccupancyGrid& map) {
  map.cells.assign(log_odds.size(), -1);
  for (size_t i = 0; i < log_odds.size(); ++i) {
    if (known[i]) map.cells[i] = toCell(log_odds[i]);
  }
}

CellRange wholeMap(const Layout& layout) { return {0, 0, layout.width - 1, layout.height - 1}; }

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
    accumulate(*submaps[s], T_map_submap[s], boxes[s], layout, resolution_m, wholeMap(layout), log_odds, known);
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
    accumulate(*submaps[s], T_map_submap[s], boxes[s], layout, resolution_m_, wholeMap(layout), cached_log_odds_,
               cached_known_);
    cached_submaps_.push_back(submaps[s]);
    cached_poses_.push_back(T_map_submap[s]);
  }
  toCells(cached_log_odds_, cached_known_, map);
  if (s == submaps.size()) return map;
  // The rest (the active submaps) on a copy of the cache under their cells only, not of the
  // whole map: the same additions in the same order as a full render.
  CellRange window;
  for (size_t k = s; k < submaps.size(); ++k) {
    const CellRange under = cellsUnder(boxes[k], layout, resolution_m_);
    if (under.empty()) continue;
    window = window.empty() ? under
                            : CellRange{std::min(window.x0, under.x0), std::min(window.y0, under.y0),
                                        std::max(window.x1, under.x1), std::max(window.y1, under.y1)};
  }
  if (window.empty()) return map;
  std::vector<float> log_odds(static_cast<size_t>(window.width()) * window.height());
  std::vector<uint8_t> known(log_odds.size());
  for (int y = window.y0; y <= window.y1; ++y) {
    const size_t from = static_cast<size_t>(y) * layout.width + window.x0;
    const size_t to = static_cast<size_t>(y - window.y0) * window.width();
    std::copy_n(cached_log_odds_.begin() + static_cast<long>(from), window.width(), log_odds.begin() + static_cast<long>(to));
    std::copy_n(cached_known_.begin() + static_cast<long>(from), window.width(), known.begin() + static_cast<long>(to));
  }
  for (; s < submaps.size(); ++s) {
    accumulate(*submaps[s], T_map_submap[s], boxes[s], layout, resolution_m_, window, log_odds, known);
  }
  for (int y = window.y0; y <= window.y1; ++y) {
    for (int x = window.x0; x <= window.x1; ++x) {
      const size_t local = static_cast<size_t>(y - window.y0) * window.width() + (x - window.x0);
      if (known[local]) map.cells[static_cast<size_t>(y) * layout.width + x] = toCell(log_odds[local]);
    }
  }
  return map;
}

}  // namespace cairn::mapping
