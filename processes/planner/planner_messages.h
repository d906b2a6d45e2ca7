#pragma once

// Conversions between bus messages and the planning library, without any bus.

#include <string>

#include "cairn/goal_t.hpp"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/path_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/sonar_ranges_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "core/pose2.h"
#include "core/time.h"
#include "planning/global_planner.h"
#include "planning/navigator.h"
#include "planning/occupancy_grid.h"

namespace cairn::planner {

// Inflates (compression 1, zlib) or copies the cells; false with a reason when the
// message is inconsistent, rotated, or does not decompress to width * height cells.
bool fromMsg(const cairn::occupancy_grid_t& msg, planning::OccupancyGrid* grid, std::string* error);
// For tests and tools: a grid as a message, zlib-compressed when `compress`.
cairn::occupancy_grid_t toMsg(Utime utime, const planning::OccupancyGrid& grid, bool compress);

Pose2 fromMsg(const cairn::wheel_odometry_t& msg);
// One echo per sensor; ranges above range_max_m (or +inf) become "no echo" (infinity).
// Empty when the arrays disagree with num_sonars.
std::vector<planning::SonarEcho> fromMsg(const cairn::sonar_ranges_t& msg);
cairn::path_t toMsg(Utime utime, const planning::Path2& path, const std::string& frame_id);
cairn::planner_status_t toMsg(Utime utime, const planning::NavigatorStatus& status);

}  // namespace cairn::planner
