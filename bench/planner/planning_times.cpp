#include "planning_times.h"

#include <algorithm>
#include <random>

#include "planning/astar_planner.h"
#include "planning/path_smoothing.h"
#include "planning/rrt_connect_planner.h"

namespace cairn::bench {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// The cells reachable from `seed` through cells of at most max_cost, 4-connected.
std::vector<Eigen::Vector2d> reachableCells(const planning::Costmap& costmap, const Eigen::Vector2d& seed, int max_cost) {
  std::vector<char> seen(static_cast<size_t>(costmap.width()) * static_cast<size_t>(costmap.height()), 0);
  std::vector<std::pair<int, int>> stack(1);
  costmap.toCell(seed, &stack[0].first, &stack[0].second);
  std::vector<Eigen::Vector2d> cells;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    if (x < 0 || y < 0 || x >= costmap.width() || y >= costmap.height()) continue;
    char& s = seen[static_cast<size_t>(y * costmap.width() + x)];
    if (s || costmap.cost(x, y) > max_cost) continue;
    s = 1;
    cells.push_back(costmap.cellCenter(x, y));
    stack.insert(stack.end(), {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}});
  }
  return cells;
}

}  // namespace

nlohmann::json planningTimes(const planning::Costmap& costmap, const planning::GlobalPlannerOptions& options,
                             const Eigen::Vector2d& inside, int pairs, unsigned seed) {
  std::mt19937 rng(seed);
  const std::vector<Eigen::Vector2d> free = reachableCells(costmap, inside, options.max_cost);
  std::uniform_int_distribution<size_t> pick(0, free.size() - 1);
  planning::RrtConnectPlanner rrt(options);
  planning::AStarPlanner astar(options);
  std::vector<double> rrt_ms, astar_ms, ratios, astar_lengths;
  int rrt_ok = 0, astar_ok = 0, rrt_outside = 0;
  for (int i = 0; i < pairs; ++i) {
    const Eigen::Vector2d start = free[pick(rng)], goal = free[pick(rng)];
    const planning::PlanResult a = astar.plan(costmap, start, goal);
    const planning::PlanResult r = rrt.plan(costmap, start, goal);
    astar_ms.push_back(1e3 * a.planning_time_s);
    rrt_ms.push_back(1e3 * r.planning_time_s);
    astar_ok += a.solved();
    rrt_ok += r.solved();
    if (a.solved()) astar_lengths.push_back(planning::pathLength(a.path));
    if (a.solved() && r.solved()) ratios.push_back(planning::pathLength(r.path) / planning::pathLength(a.path));
    rrt_outside += !r.solved() && a.solved();
  }
  const auto row = [&](const std::vector<double>& ms, int ok) {
    return nlohmann::json{{"median_ms", quantile(ms, 0.5)}, {"p95_ms", quantile(ms, 0.95)}, {"max_ms", quantile(ms, 1.0)},
                          {"success_rate", static_cast<double>(ok) / pairs}};
  };
  nlohmann::json out = {{"pairs", pairs},
                        {"reachable_cells", free.size()},
                        {"rrt_connect", row(rrt_ms, rrt_ok)},
                        {"astar", row(astar_ms, astar_ok)},
                        {"length_ratio_rrt_to_astar_median", quantile(ratios, 0.5)},
                        {"length_ratio_rrt_to_astar_p95", quantile(ratios, 0.95)},
                        {"astar_path_length_m_median", quantile(astar_lengths, 0.5)},
                        {"astar_path_length_m_max", quantile(astar_lengths, 1.0)},
                        {"rrt_failed_where_astar_solved", rrt_outside}};
  return out;
}

}  // namespace cairn::bench
