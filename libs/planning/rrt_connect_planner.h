#pragma once

#include "planning/global_planner.h"

namespace cairn::planning {

// OMPL RRT-Connect in R² over the map's bounds, with the costmap as validity checker,
// then OMPL's vertex reduction and the shared shortcuts and corner rounding.
// OMPL's random generator is seeded once per process from options.seed.
class RrtConnectPlanner : public SearchPlanner {
 public:
  explicit RrtConnectPlanner(GlobalPlannerOptions options);

 protected:
  PlanStatus search(const Traversability& traversable, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                    Path2* path) const override;
};

}  // namespace cairn::planning
