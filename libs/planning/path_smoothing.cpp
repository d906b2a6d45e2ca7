#include "planning/path_smoothing.h"

#include <algorithm>
#include <cmath>

namespace cairn::planning {
namespace {

constexpr double kMaxShortcutM = 8.0;  // bounds the quadratic search in open space

bool segmentTraversable(const Traversability& traversable, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double step = 0.5 * traversable.costmap().resolution();
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int i = 0; i <= n; ++i) {
    if (!traversable(a + (b - a) * (static_cast<double>(i) / n))) return false;
  }
  return true;
}

}  // namespace

double pathLength(const Path2& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

Path2 shortcutPath(const Path2& path, const Traversability& traversable, double cost_weight) {
  if (path.size() < 3) return path;
  const Costmap& costmap = traversable.costmap();
  const double weight = cost_weight / Costmap::kMaxBand;
  // The A* metric: length times (1 + weight * cost), sampled at half a cell.
  const auto segmentCost = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double step = 0.5 * costmap.resolution();
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += 1.0 + weight * costmap.costAt(a + (b - a) * ((k + 0.5) / n));
    return sum * (b - a).norm() / n;
  };
  Path2 out{path.front()};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t best = i + 1;
    double replaced = segmentCost(path[i], path[i + 1]);
    for (size_t j = i + 2; j < path.size(); ++j) {
      if ((path[j] - path[i]).norm() > kMaxShortcutM || !segmentTraversable(traversable, path[i], path[j])) break;
      replaced += segmentCost(path[j - 1], path[j]);
      if (segmentCost(path[i], path[j]) > replaced + 1e-9) break;
      best = j;
    }
    out.push_back(path[best]);
    i = best;
  }
  return out;
}

Path2 smoothPath(const Path2& path, const Traversability& traversable, int passes) {
  Path2 current = path;
  for (int pass = 0; pass < passes && current.size() >= 3; ++pass) {
    Path2 next{current.front()};
    for (size_t i = 1; i + 1 < current.size(); ++i) {
      const Eigen::Vector2d in = 0.75 * current[i] + 0.25 * current[i - 1];
      const Eigen::Vector2d out = 0.75 * current[i] + 0.25 * current[i + 1];
      if (segmentTraversable(traversable, in, out) && segmentTraversable(traversable, next.back(), in)) {
        next.push_back(in);
        next.push_back(out);
      } else {
        next.push_back(current[i]);
      }
    }
    next.push_back(current.back());
    current = std::move(next);
  }
  return current;
}

Path2 simplifyPath(const Path2& path, const Traversability& traversable, double cost_weight) {
  return smoothPath(shortcutPath(path, traversable, cost_weight), traversable, 2);
}

Path2 densifyPath(const Path2& path, double step_m) {
  if (path.size() < 2) return path;
  Path2 out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d d = path[i] - path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step_m)));
    for (int k = 1; k <= n; ++k) out.push_back(path[i - 1] + d * (static_cast<double>(k) / n));
  }
  return out;
}

}  // namespace cairn::planning
