#include "mapping/real_time_correlative_scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.h"

namespace cairn::mapping {
namespace {

// Sums probabilities under one rotated scan at every offset of the window, into
// sums[(dy + bound) * (2 * bound + 1) + dx + bound]. When the whole window lies inside the
// grid it reads the flat array without bounds checks: this loop is local SLAM's hot spot.
void sumWindow(const ProbabilityGrid& grid, const DiscreteScan& scan, int bound, std::vector<float>* sums) {
  const int side = 2 * bound + 1;
  sums->assign(static_cast<size_t>(side) * side, 0.f);
  Eigen::Array2i lo = Eigen::Array2i::Constant(std::numeric_limits<int>::max());
  Eigen::Array2i hi = Eigen::Array2i::Constant(std::numeric_limits<int>::min());
  for (const auto& cell : scan) {
    lo = lo.min(cell);
    hi = hi.max(cell);
  }
  const bool inside = grid.contains(lo - bound) && grid.contains(hi + bound);
  if (!inside) {
    for (int dy = -bound; dy <= bound; ++dy) {
      for (int dx = -bound; dx <= bound; ++dx) {
        float sum = 0.f;
        for (const auto& cell : scan) sum += grid.probability(cell + Eigen::Array2i(dx, dy));
        (*sums)[(dy + bound) * side + dx + bound] = sum;
      }
    }
    return;
  }
  const float* cells = grid.cells().data();
  const float min_probability = static_cast<float>(grid.options().min_probability);
  const int width = grid.width();
  for (const auto& cell : scan) {
    const float* row = cells + grid.flatIndex(cell - bound);
    float* out = sums->data();
    for (int dy = 0; dy < side; ++dy, row += width) {
      for (int dx = 0; dx < side; ++dx) *out++ += std::max(row[dx], min_probability);
    }
  }
}

}  // namespace

ScanMatchResult RealTimeCorrelativeScanMatcher::match(const Pose2& initial_T_grid_node, const PointCloud& points_node,
                                                      const ProbabilityGrid& grid) const {
  ScanMatchResult best;
  best.T_grid_node = initial_T_grid_node;
  if (points_node.empty()) return best;
  const double resolution = grid.resolution();
  const SearchWindow window = makeSearchWindow(options_.linear_search_window_m,
                                               degToRad(options_.angular_search_window_deg), points_node, resolution);
  const std::vector<DiscreteScan> scans = discretizeScans(grid, points_node, initial_T_grid_node, window);
  const int bound = window.linear_bound;
  const int side = 2 * bound + 1;
  std::vector<float> sums;
  for (int k = 0; k < window.numScans(); ++k) {
    const double rotation_cost = std::abs(window.angleOf(k)) * options_.rotation_delta_cost_weight;
    sumWindow(grid, scans[k], bound, &sums);
    for (int dy = -bound; dy <= bound; ++dy) {
      for (int dx = -bound; dx <= bound; ++dx) {
        const double mean = sums[(dy + bound) * side + dx + bound] / static_cast<double>(scans[k].size());
        if (mean <= best.score) continue;  // the discount is at most 1: it cannot win
        const double delta_cost = std::hypot(dx, dy) * resolution * options_.translation_delta_cost_weight + rotation_cost;
        const double score = mean * std::exp(-delta_cost * delta_cost);
        if (score > best.score) {
          best.found = true;
          best.score = score;
          best.T_grid_node = candidatePose(initial_T_grid_node, window, k, dx, dy, resolution);
        }
      }
    }
  }
  return best;
}

}  // namespace cairn::mapping
