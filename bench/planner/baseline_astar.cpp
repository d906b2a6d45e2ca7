#include "baseline_astar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "planning/stopwatch.h"

namespace cairn::bench {
namespace {

using planning::Costmap;
using planning::PlanStatus;

struct Node {
  double f;
  int index;
  bool operator>(const Node& other) const { return f > other.f; }
};

double heuristic(int dx, int dy) {
  const int a = std::abs(dx), b = std::abs(dy);
  return 1.001 * (std::max(a, b) + (std::sqrt(2.0) - 1.0) * std::min(a, b));
}

}  // namespace

PlanStatus BaselineAStarPlanner::search(const planning::Traversability& traversable, const Eigen::Vector2d& start,
                                        const Eigen::Vector2d& goal, planning::Path2* path) const {
  const planning::Stopwatch clock;
  const Costmap& costmap = traversable.costmap();
  int sx = 0, sy = 0, gx = 0, gy = 0;
  costmap.toCell(start, &sx, &sy);
  costmap.toCell(goal, &gx, &gy);
  const int w = costmap.width(), h = costmap.height();
  const int goal_index = gy * w + gx;
  std::vector<double> g(static_cast<size_t>(w) * static_cast<size_t>(h), std::numeric_limits<double>::infinity());
  std::vector<int> parent(g.size(), -1);
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  g[static_cast<size_t>(sy * w + sx)] = 0.0;
  open.push({heuristic(gx - sx, gy - sy), sy * w + sx});
  const double weight = options().cost_weight / Costmap::kMaxBand;
  int expansions = 0;
  while (!open.empty()) {
    const Node node = open.top();
    open.pop();
    if (node.index == goal_index) {
      for (int i = goal_index; i != -1; i = parent[static_cast<size_t>(i)]) path->push_back(costmap.cellCenter(i % w, i / w));
      std::reverse(path->begin(), path->end());
      path->front() = start;
      path->back() = goal;
      return PlanStatus::kSolved;
    }
    if (++expansions % 4096 == 0 && clock.seconds() > options().timeout_s) return PlanStatus::kTimeout;
    const int x = node.index % w, y = node.index / w;
    const double g_here = g[static_cast<size_t>(node.index)];
    if (node.f - heuristic(gx - x, gy - y) > g_here + 1e-9) continue;  // a stale queue entry
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h || !traversable.cell(nx, ny)) continue;
        const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * (1.0 + weight * costmap.cost(nx, ny));
        const size_t n = static_cast<size_t>(ny * w + nx);
        if (g_here + step >= g[n]) continue;
        g[n] = g_here + step;
        parent[n] = node.index;
        open.push({g[n] + heuristic(gx - nx, gy - ny), ny * w + nx});
      }
    }
  }
  return PlanStatus::kNoPath;
}

}  // namespace cairn::bench
