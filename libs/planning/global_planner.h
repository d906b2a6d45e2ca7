#pragma once

// Global planners behind one interface. Expected failures are statuses, never throws.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "planning/costmap.h"

namespace cairn::planning {

using Path2 = std::vector<Eigen::Vector2d>;

enum class PlanStatus { kSolved, kTimeout, kNoPath, kStartInCollision, kGoalInCollision, kGoalOutsideMap, kInvalidInput, kNoMap };
const char* toString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  Path2 path;  // start first, goal last; empty unless solved
  double planning_time_s = 0.0;
  std::string planner;  // which planner produced the result
  bool solved() const { return status == PlanStatus::kSolved; }
};

struct GlobalPlannerOptions {
  std::string planner = "rrt_connect";  // "rrt_connect" or "astar"
  bool fallback_to_astar = true;        // when RRT-Connect times out or finds nothing
  int max_cost = 128;                   // cells above this are not traversable, except...
  double endpoint_relief_m = 0.5;       // ...near a start or goal that itself lies in the band
  double timeout_s = 0.1;
  double cost_weight = 3.0;             // extra step cost at cost 252 (A* and shortcuts)
  double astar_heuristic_weight = 1.0;  // > 1: weighted A*, cost within that factor of the best
  double rrt_range_m = 2.0;             // RRT-Connect extension length
  int seed = 1;
  template <class V> void visit(V& v) {
    v("planner", planner, options::OneOf{"rrt_connect", "astar"});
    v("fallback_to_astar", fallback_to_astar);
    v("max_cost", max_cost, options::Range(1, 252));
    v("endpoint_relief_m", endpoint_relief_m, options::Range(0.0, 5.0));
    v("timeout_s", timeout_s, options::Range(0.001, 60.0));
    v("cost_weight", cost_weight, options::Range(0.0, 100.0));
    v("astar_heuristic_weight", astar_heuristic_weight, options::Range(1.0, 10.0));
    v("rrt_range_m", rrt_range_m, options::Range(0.01, 100.0));
    v("seed", seed, options::AtLeast(0));
  }
};

// Which points a path may pass: below max_cost, or below the inscribed cost within
// endpoint_relief_m of the start or goal (so a robot parked near a wall can leave).
class Traversability {
 public:
  Traversability(const Costmap& costmap, const GlobalPlannerOptions& options, const Eigen::Vector2d& start,
                 const Eigen::Vector2d& goal);
  bool operator()(const Eigen::Vector2d& p) const;
  bool cell(int ix, int iy) const;
  const Costmap& costmap() const { return costmap_; }

 private:
  bool allowed(uint8_t cost, const Eigen::Vector2d& p) const;
  const Costmap& costmap_;
  uint8_t max_cost_;
  double relief2_;
  Eigen::Vector2d start_, goal_;
};

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual PlanResult plan(const Costmap& costmap, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) = 0;
};

// Checks what every planner must reject up front; kSolved means "go ahead".
PlanStatus checkEndpoints(const Costmap& costmap, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

// The frame every concrete planner shares: endpoint checks, the traversability rule,
// timing, and the finishing simplification of what search() finds.
class SearchPlanner : public GlobalPlanner {
 public:
  SearchPlanner(const char* name, GlobalPlannerOptions options) : name_(name), options_(std::move(options)) {}
  PlanResult plan(const Costmap& costmap, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) final;

 protected:
  // Called with checked endpoints; fills the raw path from start to goal.
  virtual PlanStatus search(const Traversability& traversable, const Eigen::Vector2d& start,
                            const Eigen::Vector2d& goal, Path2* path) const = 0;
  const GlobalPlannerOptions& options() const { return options_; }

 private:
  const char* name_;
  GlobalPlannerOptions options_;
};

// RRT-Connect or A* as configured, with A* as fallback if asked.
std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const GlobalPlannerOptions& options);

}  // namespace cairn::planning
