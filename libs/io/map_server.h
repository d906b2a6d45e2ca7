#pragma once

// map_server maps: a PGM image (P5 or P2, 8 or 16 bit) and its YAML (image,
// resolution, origin, negate, occupied_thresh, free_thresh), read into map_server's
// trinary grid: row-major, row 0 at origin_y_m (the image's bottom row), cells -1
// unknown, 0 free, 100 occupied.

#include <cstdint>
#include <string>
#include <vector>

namespace cairn::io {

struct MapServerGrid {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  std::vector<int8_t> cells;
};

// Throws std::runtime_error naming the file and the reason.
MapServerGrid readMapServer(const std::string& yaml_path);

}  // namespace cairn::io
