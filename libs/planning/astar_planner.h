#pragma once

#include <cstdint>
#include <memory>

#include "planning/global_planner.h"

namespace cairn::planning {

// Grid A*, 8-connected; a step costs its length times (1 + weight * cost / 252), so
// paths keep away from walls where there is room. The octile heuristic, scaled by
// astar_heuristic_weight (1: optimal in this metric up to 0.1 % and 0.05 cells; w > 1:
// at most w times the cheapest cost, fewer cells expanded) with a 0.1 % tie-break
// towards the goal. The open list is a bucket queue on f (0.05 cells of cost wide), a
// closed cell is never expanded again, and the search arrays are kept between calls and
// cleared by a generation stamp, so a plan touches only the cells it visits (one planner
// must not plan on two threads at once).
class AStarPlanner : public SearchPlanner {
 public:
  explicit AStarPlanner(GlobalPlannerOptions options);
  ~AStarPlanner() override;
  AStarPlanner(const AStarPlanner&) = delete;
  AStarPlanner& operator=(const AStarPlanner&) = delete;

  // Cells expanded by the last search (for the bench and tests).
  int64_t lastExpansions() const;

 protected:
  PlanStatus search(const Traversability& traversable, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                    Path2* path) const override;

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace cairn::planning
