#include "mapping/real_time_correlative_scan_matcher.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::mapping {
namespace {

double meanProbability(const ProbabilityGrid& grid, const DiscreteScan& scan, int x_offset, int y_offset) {
  double sum = 0.0;
  const Eigen::Array2i offset(x_offset, y_offset);
  for (const auto& cell : scan) sum += grid.probability(cell + offset);
  return sum / static_cast<double>(scan.size());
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
  for (int k = 0; k < window.numScans(); ++k) {
    const double rotation_cost = std::abs(window.angleOf(k)) * options_.rotation_delta_cost_weight;
    for (int dy = -bound; dy <= bound; ++dy) {
      for (int dx = -bound; dx <= bound; ++dx) {
        const double delta_cost = std::hypot(dx, dy) * resolution * options_.translation_delta_cost_weight + rotation_cost;
        const double score = meanProbability(grid, scans[k], dx, dy) * std::exp(-delta_cost * delta_cost);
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
