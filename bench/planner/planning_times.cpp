#include "planning_times.h"

#include <algorithm>
#include <functional>
#include <memory>
#include <random>

#include "baseline_astar.h"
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

struct Contender {
  std::string name;
  std::unique_ptr<planning::GlobalPlanner> planner;
  std::function<double()> expansions = nullptr;  // A* variants: cells expanded by the last plan
  std::vector<double> ms = {}, ratios = {}, lengths = {}, expanded = {};
  int ok = 0;
};

}  // namespace

nlohmann::json planningTimes(const planning::Costmap& costmap, const planning::GlobalPlannerOptions& options,
                             const Eigen::Vector2d& inside, int pairs, unsigned seed) {
  std::mt19937 rng(seed);
  const std::vector<Eigen::Vector2d> free = reachableCells(costmap, inside, options.max_cost);
  std::uniform_int_distribution<size_t> pick(0, free.size() - 1);
  std::vector<Contender> contenders;
  const auto addAStar = [&](const std::string& name, double heuristic_weight) {
    planning::GlobalPlannerOptions o = options;
    o.astar_heuristic_weight = heuristic_weight;
    auto astar = std::make_unique<planning::AStarPlanner>(o);
    const planning::AStarPlanner* raw = astar.get();
    contenders.push_back({name, std::move(astar), [raw] { return static_cast<double>(raw->lastExpansions()); }});
  };
  contenders.push_back({"astar_baseline", std::make_unique<BaselineAStarPlanner>(options), nullptr});
  addAStar("astar", 1.0);
  addAStar("astar_w1.5", 1.5);
  contenders.push_back({"rrt_connect", std::make_unique<planning::RrtConnectPlanner>(options), nullptr});
  const size_t reference = 1;  // path lengths relative to optimal A*
  for (int i = 0; i < pairs; ++i) {
    const Eigen::Vector2d start = free[pick(rng)], goal = free[pick(rng)];
    std::vector<planning::PlanResult> results;
    for (Contender& c : contenders) {
      results.push_back(c.planner->plan(costmap, start, goal));
      const planning::PlanResult& r = results.back();
      c.ms.push_back(1e3 * r.planning_time_s);
      c.ok += r.solved();
      if (r.solved()) c.lengths.push_back(planning::pathLength(r.path));
      if (c.expansions) c.expanded.push_back(c.expansions());
    }
    const planning::PlanResult& a = results[reference];
    for (size_t k = 0; k < contenders.size(); ++k) {
      if (a.solved() && results[k].solved()) {
        contenders[k].ratios.push_back(planning::pathLength(results[k].path) / planning::pathLength(a.path));
      }
    }
  }
  nlohmann::json out = {{"pairs", pairs}, {"reachable_cells", free.size()}, {"rows", nlohmann::json::array()}};
  for (const Contender& c : contenders) {
    nlohmann::json row = {{"median_ms", quantile(c.ms, 0.5)},
                          {"p95_ms", quantile(c.ms, 0.95)},
                          {"max_ms", quantile(c.ms, 1.0)},
                          {"success_rate", static_cast<double>(c.ok) / pairs},
                          {"length_ratio_to_astar_median", quantile(c.ratios, 0.5)},
                          {"length_ratio_to_astar_p95", quantile(c.ratios, 0.95)},
                          {"path_length_m_median", quantile(c.lengths, 0.5)},
                          {"path_length_m_max", quantile(c.lengths, 1.0)}};
    if (!c.expanded.empty()) row["expansions_median"] = quantile(c.expanded, 0.5);
    out[c.name] = row;
    out["rows"].push_back(c.name);
  }
  const auto& base = out["astar_baseline"];
  const auto& fast = out["astar"];
  out["astar_speedup_median"] = base["median_ms"].get<double>() / std::max(1e-9, fast["median_ms"].get<double>());
  out["astar_speedup_p95"] = base["p95_ms"].get<double>() / std::max(1e-9, fast["p95_ms"].get<double>());
  return out;
}

}  // namespace cairn::bench
