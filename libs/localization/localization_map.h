#pragma once

// The frozen map a robot localizes on, in map_server layout: row-major, row 0 at
// origin_y_m, cell (x, y) covers [origin + (x, y) * resolution, ... + resolution); cells
// -1 unknown, 0 free, 100 occupied (trinary, whatever the source).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.h"

namespace cairn::localization {

struct LocalizationMap {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  std::vector<int8_t> cells;

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  int8_t at(int x, int y) const { return cells[static_cast<size_t>(y) * width + x]; }
  bool occupied(int x, int y) const { return contains(x, y) && at(x, y) >= 50; }
  bool free(int x, int y) const { return contains(x, y) && at(x, y) == 0; }
  Eigen::Array2i cellOf(double x_m, double y_m) const;
  Eigen::Vector2d cellCenter(int x, int y) const;
  // True when (x, y) lies in a free cell: where a robot may stand.
  bool isFreeAt(double x_m, double y_m) const;
  Eigen::Vector2d center() const;
  // False with a reason for sizes that disagree, no free cell or a bad resolution.
  bool isValid(std::string* error) const;
};

struct MapLoadResult {
  std::optional<LocalizationMap> map;
  std::string error;  // why it did not load, naming the file
};

// The one entry point for maps: a map_server PGM+YAML, or a state saved by the mapper
// (`cairn-mapper --save-state`, told apart by its magic), whose submaps are rendered as the
// mapper's --map-out renders them and thresholded as that PGM+YAML export reads back.
// Never throws: a map that does not load comes back with the reason.
MapLoadResult loadMap(const std::string& path);

// A map_server 0..100 / -1 grid as the trinary map (>= occupied_percent occupied,
// <= free_percent free, the rest unknown).
LocalizationMap fromOccupancyPercent(int width, int height, double resolution_m, double origin_x_m, double origin_y_m,
                                     const std::vector<int8_t>& cells, int occupied_percent = 65,
                                     int free_percent = 19);

// Writes `yaml_path` and a P5 PGM beside it (same name, .pgm), readable by loadMap and
// map_server. Throws std::runtime_error naming the file when it cannot write.
void writeMapServer(const std::string& yaml_path, const LocalizationMap& map);

}  // namespace cairn::localization
