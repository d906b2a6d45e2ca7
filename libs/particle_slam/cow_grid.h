#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "mapping/occupancy_grid.h"
#include "mapping/range_data.h"

namespace cairn::particle_slam {

// One cell in GMapping's counting model: how many beams ended here (hits) out of how many
// touched it (visits), and the sum of the hit points relative to the cell centre, so that
// scan matching uses the mean hit point, not the centre.
struct Cell {
  float sum_dx = 0.f;
  float sum_dy = 0.f;
  uint16_t hits = 0;
  uint16_t visits = 0;
  bool known() const { return visits > 0; }
  float occupancy() const { return visits > 0 ? static_cast<float>(hits) / static_cast<float>(visits) : -1.f; }
};

// A growing occupancy grid made of 32 x 32-cell tiles held by shared pointers. Copying a
// grid copies only the tile index; a tile is cloned the first time a shared copy writes
// to it (copy-on-write), so particles that descend from one parent share every tile none
// of them has changed since. Cells outside every tile read as unknown.
class CowGrid {
 public:
  static constexpr int kTileBits = 5;
  static constexpr int kTileSize = 1 << kTileBits;
  static constexpr int kTileMask = kTileSize - 1;
  struct Tile {
    std::array<Cell, kTileSize * kTileSize> cells;
  };

  explicit CowGrid(double resolution_m = 0.05);

  double resolution() const { return resolution_; }

  Eigen::Array2i cellIndex(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor(p.x() * inv_resolution_)), static_cast<int>(std::floor(p.y() * inv_resolution_))};
  }
  Eigen::Vector2d cellCenter(const Eigen::Array2i& c) const {
    return {(c.x() + 0.5) * resolution_, (c.y() + 0.5) * resolution_};
  }

  // The cell, or an unknown cell when no tile covers it.
  const Cell& cell(int x, int y) const {
    const int tx = (x >> kTileBits) - tile_x0_;
    const int ty = (y >> kTileBits) - tile_y0_;
    if (tx < 0 || ty < 0 || tx >= tiles_w_ || ty >= tiles_h_) return kUnknown;
    const Tile* tile = tiles_[static_cast<size_t>(ty) * tiles_w_ + tx].get();
    if (tile == nullptr) return kUnknown;
    return tile->cells[static_cast<size_t>((y & kTileMask) * kTileSize + (x & kTileMask))];
  }
  // A writable cell: allocates its tile, or clones it when another grid shares it.
  Cell& mutableCell(int x, int y);

  // Ray-casts a scan given in the grid frame: every cell a beam crosses (Bresenham, up to
  // and excluding the end cell) gets a visit; a return's end cell gets a visit and a hit.
  // Returns farther than `max_usable_range_m` from the origin are cut there and clear
  // space only. Misses are ignored (no-return beams say nothing reliable, as in GMapping).
  void insertScan(const mapping::RangeData& scan_grid, double max_usable_range_m);

  // The known cells as a map_server-style grid: -1 unknown, else 100 * hits / visits.
  mapping::OccupancyGrid toOccupancyGrid() const;

  // Tiles this grid points to, and how many of them no other grid shares.
  int numTiles() const;
  int numExclusiveTiles() const;
  // Adds the tiles this grid points to (to count distinct tiles over many grids).
  template <class Set> void collectTiles(Set* tiles) const {
    for (const auto& tile : tiles_) {
      if (tile) tiles->insert(tile.get());
    }
  }
  // The tile pointer covering cell (x, y), or null: lets tests check sharing.
  const Tile* tileAt(int x, int y) const;

 private:
  void growToInclude(int tx, int ty);

  static const Cell kUnknown;
  double resolution_;
  double inv_resolution_;
  int tile_x0_ = 0;  // tile coordinates of tiles_[0]
  int tile_y0_ = 0;
  int tiles_w_ = 0;
  int tiles_h_ = 0;
  std::vector<std::shared_ptr<Tile>> tiles_;
};

}  // namespace cairn::particle_slam
