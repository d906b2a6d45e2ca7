#pragma once

// The bench's same-run baseline for A*: libs/planning's grid A* as it was before it
// was made faster (commit a915372): std::priority_queue of doubles, fresh g and parent
// arrays per call, stale entries skipped by their f. Same metric, same heuristic.

#include "planning/global_planner.h"

namespace cairn::bench {

class BaselineAStarPlanner : public planning::SearchPlanner {
 public:
  explicit BaselineAStarPlanner(planning::GlobalPlannerOptions options)
      : SearchPlanner("astar_baseline", std::move(options)) {}

 protected:
  planning::PlanStatus search(const planning::Traversability& traversable, const Eigen::Vector2d& start,
                              const Eigen::Vector2d& goal, planning::Path2* path) const override;
};

}  // namespace cairn::bench
