#pragma once

// The one 2D grid of the stack, in map_server / nav_msgs/OccupancyGrid layout: row-major,
// row 0 at the bottom (y = origin_y_m), cell (x, y) covers [origin + (x, y) * resolution,
// ... + resolution). Cells are -1 unknown or 0..100 occupancy in percent; a trinary map
// (localization) holds only -1, 0 and 100. Maps read from or written to map_server files,
// rendered by the mapper, planned on and localized on are all this type.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cairn::core {

struct GridMap {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;  // the corner of cell (0, 0); the grid is not rotated
  double origin_y_m = 0.0;
  std::vector<int8_t> cells;

  bool empty() const { return width <= 0 || height <= 0; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  int8_t at(int x, int y) const { return cells[static_cast<size_t>(y) * width + x]; }
  // The cell holding (x_m, y_m) (may lie outside the grid).
  Eigen::Array2i cellOf(double x_m, double y_m) const;
  Eigen::Vector2d cellCenter(int x, int y) const;
  Eigen::Vector2d center() const;
  // False with a reason for a negative size, a cell count other than width * height, a
  // resolution that is not finite and positive, a non-finite origin or a cell outside
  // -1..100. An empty grid (0 x 0, no cells) is valid.
  bool isValid(std::string* error) const;

  // Same layout and cells, compared exactly.
  bool operator==(const GridMap& other) const;
  bool operator!=(const GridMap& other) const { return !(*this == other); }
};

}  // namespace cairn::core
