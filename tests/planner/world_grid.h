#pragma once

// The simulator's segment world as an occupancy grid for the planner, for tests and
// the bench (the planner itself never links the simulator).

#include <string>

#include "core/pose2.h"
#include "planning/occupancy_grid.h"

namespace cairn::planner_test {

// Rasterizes a segment file; cells are expressed in the frame `T_frame_world` maps the
// world into (translation only: the grid stays axis-aligned).
planning::OccupancyGrid worldGrid(const std::string& segments_file, const Eigen::Vector2d& p_frame_world_origin,
                                  double resolution_m = 0.05);

}  // namespace cairn::planner_test
