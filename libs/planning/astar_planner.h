#pragma once

#include "planning/global_planner.h"

namespace cairn::planning {

// Grid A*, 8-connected; a step costs its length times (1 + weight * cost / 252), so
// paths keep away from walls where there is room. The octile heuristic, with a 0.1 %
// tie-break, keeps paths within 0.1 % of the cheapest.
class AStarPlanner : public SearchPlanner {
 public:
  explicit AStarPlanner(GlobalPlannerOptions options) : SearchPlanner("astar", std::move(options)) {}

 protected:
  PlanStatus search(const Traversability& traversable, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                    Path2* path) const override;
};

}  // namespace cairn::planning
