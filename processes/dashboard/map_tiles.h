#pragma once

// Splits an occupancy grid into square tiles and finds the ones that changed, so the
// browser gets only what is new on each map update.

#include <cstdint>
#include <vector>

namespace cairn::dashboard {

struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution_m = 0.0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  bool operator==(const GridGeometry& o) const {
    return width == o.width && height == o.height && resolution_m == o.resolution_m && origin_x_m == o.origin_x_m &&
           origin_y_m == o.origin_y_m;
  }
};

struct Tile {
  int tx = 0, ty = 0;  // tile column and row; row 0 at the grid's origin
  int width = 0, height = 0;
  std::vector<int8_t> cells;  // row-major within the tile
};

class MapTiles {
 public:
  explicit MapTiles(int tile_size = 64) : tile_size_(tile_size) {}

  // Takes a new grid; returns the tiles that differ from the previous grid (all of
  // them when the geometry changed, in which case *geometry_changed is set).
  std::vector<Tile> update(const GridGeometry& geometry, const std::vector<int8_t>& cells, bool* geometry_changed);
  int tileSize() const { return tile_size_; }
  const GridGeometry& geometry() const { return geometry_; }

 private:
  Tile extract(const std::vector<int8_t>& cells, int tx, int ty) const;

  int tile_size_;
  GridGeometry geometry_;
  std::vector<int8_t> cells_;
};

}  // namespace cairn::dashboard
