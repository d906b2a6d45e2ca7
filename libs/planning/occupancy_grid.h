#pragma once

#include <string>

#include "core/grid_map.h"

namespace cairn::planning {

// The static map the planner plans on: the stack's one grid (map_server layout, cells -1
// unknown or 0..100 occupancy percent).
using OccupancyGrid = core::GridMap;

// Loads a map_server PGM (P5/P2) + YAML map (image, resolution, origin, negate,
// occupied_thresh, free_thresh). Throws std::runtime_error naming the file and reason.
OccupancyGrid loadMapFile(const std::string& yaml_path);

}  // namespace cairn::planning
