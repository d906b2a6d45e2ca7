#include "planning/global_planner.h"

#include <cmath>

#include "planning/astar_planner.h"
#include "planning/path_smoothing.h"
#include "planning/path_tracker.h"
#include "planning/rrt_connect_planner.h"
#include "planning/test_grids.h"
#include "testing/catch.h"

namespace cairn::planning {
namespace {

// A 6 x 4 m room split by a wall at x = 3 m with a gap at the top.
Costmap splitRoom() { return Costmap(test::withWall(test::boxGrid(), 30, 0, 27), CostmapOptions{}); }

// Every point of the densified path is traversable.
bool pathIsFree(const Costmap& costmap, const Path2& path) {
  for (const Eigen::Vector2d& p : densifyPath(path, 0.02)) {
    if (costmap.costAt(p) >= Costmap::kInscribed) return false;
  }
  return true;
}

std::unique_ptr<GlobalPlanner> planner(const std::string& name) {
  GlobalPlannerOptions options;
  options.planner = name;
  options.fallback_to_astar = false;
  options.timeout_s = 1.0;
  return makeGlobalPlanner(options);
}

}  // namespace

TEST_CASE("both planners find a collision-free path through the gap") {
  const Costmap costmap = splitRoom();
  const Eigen::Vector2d start(1.0, 1.0), goal(5.0, 1.0);
  for (const std::string name : {"astar", "rrt_connect"}) {
    INFO(name);
    const PlanResult result = planner(name)->plan(costmap, start, goal);
    REQUIRE(result.status == PlanStatus::kSolved);
    CHECK(result.planner == name);
    CHECK(result.path.front() == start);
    CHECK(result.path.back() == goal);
    CHECK(pathIsFree(costmap, result.path));
    CHECK(pathLength(result.path) > 2.0 * 2.0);  // has to go up to the gap and back down
    CHECK(pathLength(result.path) < 9.0);
  }
}

TEST_CASE("planners report bad endpoints as statuses") {
  const Costmap costmap = splitRoom();
  for (const std::string name : {"astar", "rrt_connect"}) {
    INFO(name);
    auto p = planner(name);
    CHECK(p->plan(costmap, {1.0, 1.0}, {10.0, 1.0}).status == PlanStatus::kGoalOutsideMap);
    CHECK(p->plan(costmap, {1.0, 1.0}, {3.05, 1.0}).status == PlanStatus::kGoalInCollision);
    CHECK(p->plan(costmap, {0.05, 1.0}, {5.0, 1.0}).status == PlanStatus::kStartInCollision);
    CHECK(p->plan(costmap, {1.0, 1.0}, {std::nan(""), 1.0}).status == PlanStatus::kInvalidInput);
    CHECK(p->plan(Costmap(), {1.0, 1.0}, {5.0, 1.0}).status == PlanStatus::kNoMap);
  }
}

TEST_CASE("a closed wall gives no path from A* and a timeout from RRT-Connect, which falls back to A*") {
  const Costmap closed(test::withWall(test::boxGrid(), 30, 0, 39), CostmapOptions{});
  CHECK(planner("astar")->plan(closed, {1.0, 1.0}, {5.0, 1.0}).status == PlanStatus::kNoPath);
  GlobalPlannerOptions options;
  options.timeout_s = 0.02;
  CHECK(RrtConnectPlanner(options).plan(closed, {1.0, 1.0}, {5.0, 1.0}).status == PlanStatus::kTimeout);
  const PlanResult fallback = makeGlobalPlanner(options)->plan(closed, {1.0, 1.0}, {5.0, 1.0});
  CHECK(fallback.status == PlanStatus::kNoPath);
  CHECK(fallback.planner == "astar");
}

TEST_CASE("A* keeps away from walls where there is room") {
  const Costmap costmap(test::boxGrid(), CostmapOptions{});
  const PlanResult result = planner("astar")->plan(costmap, {0.5, 0.5}, {5.5, 0.5});
  REQUIRE(result.solved());
  // The straight line at y = 0.5 runs through the wall band; the path lifts off it.
  double highest = 0.0;
  for (const auto& p : result.path) highest = std::max(highest, p.y());
  CHECK(highest > 0.6);
}

TEST_CASE("a start near a wall, inside the cost band, can still leave") {
  const Costmap costmap(test::boxGrid(), CostmapOptions{});
  const Eigen::Vector2d start(0.35, 2.0);  // 0.3 m from the wall cell: cost above max_cost
  REQUIRE(costmap.costAt(start) > 128);
  CHECK(planner("astar")->plan(costmap, start, {5.0, 2.0}).solved());
  CHECK(planner("rrt_connect")->plan(costmap, start, {5.0, 2.0}).solved());
}

}  // namespace cairn::planning
