#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planning/costmap.h"
#include "planning/global_planner.h"

namespace cairn::bench {

// Every planner on the same random start/goal pairs, drawn from the free space
// connected to `inside`: RRT-Connect, A*, weighted A* (heuristic x 1.5), and the
// pre-optimisation A* as the same-run baseline. Per planner: planning time
// median, p95 and max, success rate, path length over A*'s; A*'s speed-up over the
// baseline. "rows" lists the planners in table order.
nlohmann::json planningTimes(const planning::Costmap& costmap, const planning::GlobalPlannerOptions& options,
                             const Eigen::Vector2d& inside, int pairs, unsigned seed);

}  // namespace cairn::bench
