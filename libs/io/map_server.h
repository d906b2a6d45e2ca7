#pragma once

// map_server maps: a PGM image (P5 or P2, 8 or 16 bit) and its YAML (image,
// resolution, origin, negate, occupied_thresh, free_thresh), read into map_server's
// trinary grid: row-major, row 0 at origin_y_m (the image's bottom row), cells -1
// unknown, 0 free, 100 occupied.

#include <string>

#include "core/grid_map.h"

namespace cairn::io {

// Throws std::runtime_error naming the file and the reason.
core::GridMap readMapServer(const std::string& yaml_path);

// Writes `yaml_path` and a binary PGM beside it (same stem), as map_saver does: cells
// (-1 unknown, else 0..100 occupancy) become 0 (occupied, >= 65), 254 (free, <= 19)
// or 205 (unknown or in between). Throws std::runtime_error when a file cannot be written or
// the grid is not valid (core::GridMap::isValid).
void writeMapServer(const std::string& yaml_path, const core::GridMap& grid);

}  // namespace cairn::io
