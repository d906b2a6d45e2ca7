#pragma once

// The frozen map a robot localizes on: the stack's one grid (core::GridMap, map_server
// layout) holding trinary cells -1 unknown, 0 free, 100 occupied, whatever the source.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid_map.h"
#include "core/pose2.h"

namespace cairn::localization {

struct LocalizationMap : core::GridMap {
  bool occupied(int x, int y) const { return contains(x, y) && at(x, y) >= 50; }
  bool free(int x, int y) const { return contains(x, y) && at(x, y) == 0; }
  // True when (x, y) lies in a free cell: where a robot may stand.
  bool isFreeAt(double x_m, double y_m) const;
};

struct MapLoadResult {
  std::optional<LocalizationMap> map;
  std::string error;  // why it did not load, naming the file
};

// The one entry point for maps: a map_server PGM+YAML, or a state saved by the mapper
// (`cairn-mapper --save-state`, told apart by its magic), whose submaps are rendered as the
// mapper's --map-out renders them and thresholded as that PGM+YAML export reads back.
// Never throws: a map that does not load, is empty, not a valid grid or has no free cell
// comes back with the reason.
MapLoadResult loadMap(const std::string& path);

// A map_server 0..100 / -1 grid as the trinary map (>= occupied_percent occupied,
// <= free_percent free, the rest unknown).
LocalizationMap fromOccupancyPercent(const core::GridMap& grid, int occupied_percent = 65, int free_percent = 19);

// Writes `yaml_path` and a P5 PGM beside it (same name, .pgm), readable by loadMap and
// map_server. Throws std::runtime_error naming the file when it cannot write.
void writeMapServer(const std::string& yaml_path, const LocalizationMap& map);

}  // namespace cairn::localization
