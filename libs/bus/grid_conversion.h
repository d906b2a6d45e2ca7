#pragma once

// The cells of an occupancy_grid_t (raw or zlib-compressed bytes) and back, for every
// process that sends or reads maps; each keeps its own grid type.

#include <cstdint>
#include <string>
#include <vector>

#include "cairn/occupancy_grid_t.hpp"
#include "core/grid_map.h"
#include "core/time.h"

namespace cairn::bus {

struct GridHeader {
  Utime utime = 0;
  std::string frame_id = "map";
  double resolution_m = 0.05;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  double origin_yaw_rad = 0.0;
  int width = 0;
  int height = 0;
};

// width * height cells (-1, 0..100), zlib-compressed (fastest level) when `compress`.
cairn::occupancy_grid_t toGridMsg(const GridHeader& header, const std::vector<int8_t>& cells, bool compress = true);
// The stack's grid (frame "map", not rotated) stamped `utime`.
cairn::occupancy_grid_t toGridMsg(Utime utime, const core::GridMap& grid, bool compress = true);

// The cells of `msg`; false with *error when the sizes, the compression or the zlib
// data do not add up to width * height cells.
bool gridCells(const cairn::occupancy_grid_t& msg, std::vector<int8_t>* cells, std::string* error);

}  // namespace cairn::bus
