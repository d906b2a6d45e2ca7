#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cairn::planning {

// A static occupancy grid in map_server layout: row-major, row 0 at origin_y_m, cells
// -1 unknown or 0..100 occupancy percent. The origin is the corner of cell (0, 0).
struct OccupancyGrid {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  std::vector<int8_t> cells;

  bool empty() const { return width <= 0 || height <= 0; }
  // False with a reason for sizes that disagree, a bad resolution or out-of-range cells.
  bool isValid(std::string* error) const;
};

// Loads a map_server PGM (P5/P2) + YAML map (image, resolution, origin, negate,
// occupied_thresh, free_thresh). Throws std::runtime_error naming the file and reason.
OccupancyGrid loadMapFile(const std::string& yaml_path);

}  // namespace cairn::planning
