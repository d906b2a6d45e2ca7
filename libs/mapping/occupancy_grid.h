#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/pose2.h"
#include "mapping/submap.h"

namespace cairn::mapping {

// A map in map_server / nav_msgs/OccupancyGrid layout: row-major, row 0 at the bottom
// (y = origin), cell (x, y) covers [origin + (x, y) * resolution, ... + resolution).
// Values: -1 unknown, 0..100 occupancy probability in percent.
struct OccupancyGrid {
  double resolution_m = 0.05;
  Pose2 T_map_origin;  // lower-left corner of cell (0, 0); yaw is 0
  int width = 0;
  int height = 0;
  std::vector<int8_t> cells;
  int8_t at(int x, int y) const { return cells[static_cast<size_t>(y) * width + x]; }
};

// Fuses submaps placed at T_map_submap: per map cell, the log-odds of every submap cell
// under it add up (each submap is independent evidence about that cell).
OccupancyGrid renderOccupancyGrid(const std::vector<std::shared_ptr<const Submap>>& submaps,
                                  const std::vector<Pose2>& T_map_submap, double resolution_m);

}  // namespace cairn::mapping
