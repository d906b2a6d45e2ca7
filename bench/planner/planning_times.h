#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planning/costmap.h"
#include "planning/global_planner.h"

namespace cairn::bench {

// RRT-Connect and A* on the same random start/goal pairs, drawn from the free space
// connected to `inside`: planning time median and p95, success rate, and
// RRT-Connect's path length over A*'s.
nlohmann::json planningTimes(const planning::Costmap& costmap, const planning::GlobalPlannerOptions& options,
                             const Eigen::Vector2d& inside, int pairs, unsigned seed);

}  // namespace cairn::bench
