#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "planning/occupancy_grid.h"

namespace cairn::planning {

using Segment2 = std::pair<Eigen::Vector2d, Eigen::Vector2d>;

// Rasterizes wall segments into a grid covering them plus margin_m: cells a segment
// passes through are 100, all others 0. For feeding the planner a known world.
OccupancyGrid rasterizeSegments(const std::vector<Segment2>& segments, double resolution_m, double margin_m);

}  // namespace cairn::planning
