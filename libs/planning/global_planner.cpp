#include "planning/global_planner.h"

#include "core/options_check.h"
#include "planning/astar_planner.h"
#include "planning/path_smoothing.h"
#include "planning/rrt_connect_planner.h"
#include "planning/stopwatch.h"

namespace cairn::planning {
namespace {

// Runs the primary planner and, when it times out or finds nothing, the fallback.
class FallbackPlanner : public GlobalPlanner {
 public:
  FallbackPlanner(std::unique_ptr<GlobalPlanner> primary, std::unique_ptr<GlobalPlanner> fallback)
      : primary_(std::move(primary)), fallback_(std::move(fallback)) {}
  PlanResult plan(const Costmap& costmap, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) override {
    PlanResult result = primary_->plan(costmap, start, goal);
    if (result.status != PlanStatus::kTimeout && result.status != PlanStatus::kNoPath) return result;
    const double spent_s = result.planning_time_s;
    result = fallback_->plan(costmap, start, goal);
    result.planning_time_s += spent_s;
    return result;
  }

 private:
  std::unique_ptr<GlobalPlanner> primary_, fallback_;
};

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kNoPath: return "no_path";
    case PlanStatus::kStartInCollision: return "start_in_collision";
    case PlanStatus::kGoalInCollision: return "goal_in_collision";
    case PlanStatus::kGoalOutsideMap: return "goal_outside_map";
    case PlanStatus::kInvalidInput: return "invalid_input";
    case PlanStatus::kNoMap: return "no_map";
  }
  return "unknown";
}

Traversability::Traversability(const Costmap& costmap, const GlobalPlannerOptions& options, const Eigen::Vector2d& start,
                               const Eigen::Vector2d& goal)
    : costmap_(costmap),
      max_cost_(static_cast<uint8_t>(options.max_cost)),
      relief2_(options.endpoint_relief_m * options.endpoint_relief_m),
      start_(start),
      goal_(goal) {}

bool Traversability::allowed(uint8_t cost, const Eigen::Vector2d& p) const {
  if (cost <= max_cost_) return true;
  if (cost >= Costmap::kInscribed) return false;
  return (p - start_).squaredNorm() <= relief2_ || (p - goal_).squaredNorm() <= relief2_;
}

bool Traversability::operator()(const Eigen::Vector2d& p) const { return allowed(costmap_.costAt(p), p); }

bool Traversability::cell(int ix, int iy) const { return allowed(costmap_.cost(ix, iy), costmap_.cellCenter(ix, iy)); }

PlanStatus checkEndpoints(const Costmap& costmap, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  if (costmap.empty()) return PlanStatus::kNoMap;
  if (!start.allFinite() || !goal.allFinite()) return PlanStatus::kInvalidInput;
  if (!costmap.inside(goal)) return PlanStatus::kGoalOutsideMap;
  if (!costmap.inside(start) || costmap.costAt(start) >= Costmap::kInscribed) return PlanStatus::kStartInCollision;
  if (costmap.costAt(goal) >= Costmap::kInscribed) return PlanStatus::kGoalInCollision;
  return PlanStatus::kSolved;
}

PlanResult SearchPlanner::plan(const Costmap& costmap, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  const Stopwatch clock;
  PlanResult result;
  result.planner = name_;
  result.status = checkEndpoints(costmap, start, goal);
  if (result.status == PlanStatus::kSolved) {
    const Traversability traversable(costmap, options_, start, goal);
    Path2 raw;
    result.status = search(traversable, start, goal, &raw);
    if (result.solved()) result.path = simplifyPath(raw, traversable, options_.cost_weight);
  }
  result.planning_time_s = clock.seconds();
  return result;
}

std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const GlobalPlannerOptions& options) {
  options::check(options, "global planner options");  // options built in code are checked as a config is
  if (options.planner == "astar") return std::make_unique<AStarPlanner>(options);
  auto rrt = std::make_unique<RrtConnectPlanner>(options);
  if (!options.fallback_to_astar) return rrt;
  return std::make_unique<FallbackPlanner>(std::move(rrt), std::make_unique<AStarPlanner>(options));
}

}  // namespace cairn::planning
