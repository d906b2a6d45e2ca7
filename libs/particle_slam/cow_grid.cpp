#include "particle_slam/cow_grid.h"

#include <algorithm>
#include <limits>

namespace cairn::particle_slam {

const Cell CowGrid::kUnknown{};

CowGrid::CowGrid(double resolution_m) : resolution_(resolution_m), inv_resolution_(1.0 / resolution_m) {}

void CowGrid::growToInclude(int tx, int ty) {
  if (tiles_w_ == 0) {
    tile_x0_ = tx - 2;
    tile_y0_ = ty - 2;
    tiles_w_ = tiles_h_ = 5;
    tiles_.assign(static_cast<size_t>(tiles_w_) * tiles_h_, nullptr);
    return;
  }
  if (tx >= tile_x0_ && ty >= tile_y0_ && tx < tile_x0_ + tiles_w_ && ty < tile_y0_ + tiles_h_) return;
  // Grow each side that must grow by at least half the current size, so growth stays cheap.
  int x0 = tile_x0_, y0 = tile_y0_, x1 = tile_x0_ + tiles_w_, y1 = tile_y0_ + tiles_h_;
  if (tx < x0) x0 = std::min(tx, x0 - tiles_w_ / 2);
  if (tx >= x1) x1 = std::max(tx + 1, x1 + tiles_w_ / 2);
  if (ty < y0) y0 = std::min(ty, y0 - tiles_h_ / 2);
  if (ty >= y1) y1 = std::max(ty + 1, y1 + tiles_h_ / 2);
  std::vector<std::shared_ptr<Tile>> grown(static_cast<size_t>(x1 - x0) * (y1 - y0));
  for (int y = 0; y < tiles_h_; ++y) {
    for (int x = 0; x < tiles_w_; ++x) {
      grown[static_cast<size_t>(y + tile_y0_ - y0) * (x1 - x0) + (x + tile_x0_ - x0)] =
          std::move(tiles_[static_cast<size_t>(y) * tiles_w_ + x]);
    }
  }
  tiles_ = std::move(grown);
  tile_x0_ = x0;
  tile_y0_ = y0;
  tiles_w_ = x1 - x0;
  tiles_h_ = y1 - y0;
}

Cell& CowGrid::mutableCell(int x, int y) {
  const int tx = x >> kTileBits;
  const int ty = y >> kTileBits;
  growToInclude(tx, ty);
  auto& tile = tiles_[static_cast<size_t>(ty - tile_y0_) * tiles_w_ + (tx - tile_x0_)];
  if (!tile) {
    tile = std::make_shared<Tile>();
  } else if (tile.use_count() > 1) {
    tile = std::make_shared<Tile>(*tile);  // copy on write
  }
  return tile->cells[static_cast<size_t>((y & kTileMask) * kTileSize + (x & kTileMask))];
}

namespace {

// Visits the cells from a to b (Bresenham), excluding b.
template <class F> void traceLine(Eigen::Array2i a, const Eigen::Array2i& b, F&& visit) {
  const int dx = std::abs(b.x() - a.x());
  const int dy = -std::abs(b.y() - a.y());
  const int sx = a.x() < b.x() ? 1 : -1;
  const int sy = a.y() < b.y() ? 1 : -1;
  int error = dx + dy;
  while (a.x() != b.x() || a.y() != b.y()) {
    visit(a.x(), a.y());
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      a.x() += sx;
    }
    if (e2 <= dx) {
      error += dx;
      a.y() += sy;
    }
  }
}

void visitCell(Cell& c) {
  if (c.visits == std::numeric_limits<uint16_t>::max()) {  // keep the ratio, halve the counts
    c.visits /= 2;
    c.hits /= 2;
    c.sum_dx *= 0.5f;
    c.sum_dy *= 0.5f;
  }
  ++c.visits;
}

}  // namespace

void CowGrid::insertScan(const mapping::RangeData& scan_grid, double max_usable_range_m) {
  const Eigen::Vector2d origin = scan_grid.origin.cast<double>();
  const Eigen::Array2i origin_cell = cellIndex(origin);
  for (const Eigen::Vector2f& point : scan_grid.returns) {
    Eigen::Vector2d end = point.cast<double>();
    const double range = (end - origin).norm();
    const bool hit = range <= max_usable_range_m;
    if (!hit) end = origin + (end - origin) * (max_usable_range_m / range);
    const Eigen::Array2i end_cell = cellIndex(end);
    traceLine(origin_cell, end_cell, [this](int x, int y) { visitCell(mutableCell(x, y)); });
    Cell& c = mutableCell(end_cell.x(), end_cell.y());
    visitCell(c);
    if (hit) {
      const Eigen::Vector2d offset = end - cellCenter(end_cell);
      ++c.hits;
      c.sum_dx += static_cast<float>(offset.x());
      c.sum_dy += static_cast<float>(offset.y());
    }
  }
}

mapping::OccupancyGrid CowGrid::toOccupancyGrid() const {
  mapping::OccupancyGrid grid;
  grid.resolution_m = resolution_;
  int min_x = std::numeric_limits<int>::max(), min_y = min_x, max_x = std::numeric_limits<int>::min(), max_y = max_x;
  for (int ty = 0; ty < tiles_h_; ++ty) {
    for (int tx = 0; tx < tiles_w_; ++tx) {
      const Tile* tile = tiles_[static_cast<size_t>(ty) * tiles_w_ + tx].get();
      if (tile == nullptr) continue;
      for (int i = 0; i < kTileSize * kTileSize; ++i) {
        if (!tile->cells[static_cast<size_t>(i)].known()) continue;
        const int x = (tx + tile_x0_) * kTileSize + (i & kTileMask);
        const int y = (ty + tile_y0_) * kTileSize + (i >> kTileBits);
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
    }
  }
  if (min_x > max_x) return grid;
  grid.width = max_x - min_x + 1;
  grid.height = max_y - min_y + 1;
  grid.origin_x_m = min_x * resolution_;
  grid.origin_y_m = min_y * resolution_;
  grid.cells.assign(static_cast<size_t>(grid.width) * grid.height, -1);
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const Cell& c = cell(x + min_x, y + min_y);
      if (c.known()) grid.cells[static_cast<size_t>(y) * grid.width + x] = static_cast<int8_t>(std::lround(100.0 * c.occupancy()));
    }
  }
  return grid;
}

int CowGrid::numTiles() const {
  return static_cast<int>(std::count_if(tiles_.begin(), tiles_.end(), [](const auto& t) { return t != nullptr; }));
}

int CowGrid::numExclusiveTiles() const {
  return static_cast<int>(
      std::count_if(tiles_.begin(), tiles_.end(), [](const auto& t) { return t != nullptr && t.use_count() == 1; }));
}

const CowGrid::Tile* CowGrid::tileAt(int x, int y) const {
  const int tx = (x >> kTileBits) - tile_x0_;
  const int ty = (y >> kTileBits) - tile_y0_;
  if (tx < 0 || ty < 0 || tx >= tiles_w_ || ty >= tiles_h_) return nullptr;
  return tiles_[static_cast<size_t>(ty) * tiles_w_ + tx].get();
}

}  // namespace cairn::particle_slam
