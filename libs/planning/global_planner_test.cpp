#include "planning/global_planner.h"

#include <cmath>
#include <queue>
#include <random>
#include <tuple>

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

namespace cairn::planning {
namespace {

// A* with its raw search exposed, to compare the cost of what it finds with Dijkstra's.
struct ExposedAStar : AStarPlanner {
  using AStarPlanner::AStarPlanner;
  using AStarPlanner::search;
};

double stepCost(const Costmap& costmap, double weight, int x0, int y0, int x1, int y1) {
  const double len = (x0 != x1 && y0 != y1) ? std::sqrt(2.0) : 1.0;
  return len * (1.0 + weight * costmap.cost(x1, y1));
}

// Exact cheapest cost from start to goal cell in A*'s metric: plain Dijkstra.
double dijkstraCost(const Traversability& traversable, double weight, int sx, int sy, int gx, int gy) {
  const Costmap& costmap = traversable.costmap();
  const int w = costmap.width(), h = costmap.height();
  std::vector<double> dist(static_cast<size_t>(w * h), 1e300);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[static_cast<size_t>(sy * w + sx)] = 0.0;
  queue.push({0.0, sy * w + sx});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[static_cast<size_t>(i)]) continue;
    if (i == gy * w + gx) return d;
    const int x = i % w, y = i / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h || !traversable.cell(nx, ny)) continue;
        const double nd = d + stepCost(costmap, weight, x, y, nx, ny);
        if (nd < dist[static_cast<size_t>(ny * w + nx)]) {
          dist[static_cast<size_t>(ny * w + nx)] = nd;
          queue.push({nd, ny * w + nx});
        }
      }
    }
  }
  return -1.0;
}

double rawPathCost(const Costmap& costmap, double weight, const Path2& raw) {
  double sum = 0.0;
  for (size_t k = 1; k < raw.size(); ++k) {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    costmap.toCell(raw[k - 1], &x0, &y0);
    costmap.toCell(raw[k], &x1, &y1);
    REQUIRE(std::max(std::abs(x1 - x0), std::abs(y1 - y0)) == 1);  // 8-connected steps
    sum += stepCost(costmap, weight, x0, y0, x1, y1);
  }
  return sum;
}

// A 12 x 8 m room with random pillars.
OccupancyGrid clutteredGrid(unsigned seed) {
  OccupancyGrid grid = test::boxGrid(120, 80);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(5, 114), y(5, 74);
  for (int k = 0; k < 25; ++k) {
    const int cx = x(rng), cy = y(rng);
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) grid.cells[static_cast<size_t>((cy + dy) * grid.width + cx + dx)] = 100;
    }
  }
  return grid;
}

}  // namespace

TEST_CASE("A* finds Dijkstra's cheapest cost within its tie-break and bucket width, weighted A* within its weight") {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Costmap costmap(clutteredGrid(seed), CostmapOptions{});
    GlobalPlannerOptions options;
    options.timeout_s = 10.0;
    const double weight = options.cost_weight / Costmap::kMaxBand;
    ExposedAStar exact(options);
    options.astar_heuristic_weight = 1.5;
    ExposedAStar weighted(options);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> px(0.3, 11.7), py(0.3, 7.7);
    int compared = 0;
    for (int pair = 0; pair < 20; ++pair) {
      const Eigen::Vector2d start(px(rng), py(rng)), goal(px(rng), py(rng));
      if (checkEndpoints(costmap, start, goal) != PlanStatus::kSolved) continue;
      const Traversability traversable(costmap, options, start, goal);
      int sx = 0, sy = 0, gx = 0, gy = 0;
      costmap.toCell(start, &sx, &sy);
      costmap.toCell(goal, &gx, &gy);
      const double best = dijkstraCost(traversable, weight, sx, sy, gx, gy);
      Path2 a, b;
      const PlanStatus status = exact.search(traversable, start, goal, &a);
      weighted.search(traversable, start, goal, &b);
      INFO("seed " << seed << " pair " << pair << " best " << best);
      if (best < 0.0) {
        CHECK(status == PlanStatus::kNoPath);
        continue;
      }
      REQUIRE(status == PlanStatus::kSolved);
      if (sx == gx && sy == gy) continue;
      const double found = rawPathCost(costmap, weight, a), found_weighted = rawPathCost(costmap, weight, b);
      CHECK(found >= best - 1e-6);
      CHECK(found <= best * 1.001 + 0.05 + 1e-3);
      CHECK(found_weighted <= best * 1.5 * 1.001 + 0.05 + 1e-3);
      CHECK(exact.lastExpansions() > 0);
      ++compared;
    }
    CHECK(compared >= 10);
  }
}

TEST_CASE("A* reuses its search arrays across plans and map sizes with the same results as a fresh planner") {
  const Costmap small(test::withWall(test::boxGrid(), 30, 0, 27), CostmapOptions{});
  const Costmap large(clutteredGrid(7), CostmapOptions{});
  GlobalPlannerOptions options;
  options.timeout_s = 10.0;
  AStarPlanner reused(options);
  const Eigen::Vector2d s1(1.0, 1.0), g1(5.0, 1.0);
  const PlanResult first = reused.plan(small, s1, g1);
  REQUIRE(first.solved());
  for (int round = 0; round < 3; ++round) {
    for (const auto& [map, start, goal] :
         {std::tuple{&large, Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(11.5, 7.5)}, std::tuple{&small, s1, g1}}) {
      AStarPlanner fresh(options);
      const PlanResult a = reused.plan(*map, start, goal), b = fresh.plan(*map, start, goal);
      CHECK(a.status == b.status);
      CHECK(a.path == b.path);
    }
  }
  CHECK(reused.plan(small, s1, g1).path == first.path);
}

}  // namespace cairn::planning
