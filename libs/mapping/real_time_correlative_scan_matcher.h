#pragma once

#include "mapping/search_window.h"

namespace cairn::mapping {

// Cartographer's 2D defaults: 0.1 m, 20 degrees, weights 0.1 and 0.1.
struct RealTimeCorrelativeScanMatcherOptions {
  double linear_search_window_m = 0.1;
  double angular_search_window_deg = 20.0;
  double translation_delta_cost_weight = 0.1;
  double rotation_delta_cost_weight = 0.1;
  template <class V> void visit(V& v) {
    v("linear_search_window_m", linear_search_window_m, options::Range(0.0, 10.0));
    v("angular_search_window_deg", angular_search_window_deg, options::Range(0.0, 180.0));
    v("translation_delta_cost_weight", translation_delta_cost_weight, options::AtLeast(0.0));
    v("rotation_delta_cost_weight", rotation_delta_cost_weight, options::AtLeast(0.0));
  }
};

// Exhaustive search of the window around an initial pose: the mean probability under the
// scan points, discounted by how far the candidate is from the initial pose.
class RealTimeCorrelativeScanMatcher {
 public:
  explicit RealTimeCorrelativeScanMatcher(const RealTimeCorrelativeScanMatcherOptions& options) : options_(options) {}

  ScanMatchResult match(const Pose2& initial_T_grid_node, const PointCloud& points_node,
                        const ProbabilityGrid& grid) const;

 private:
  RealTimeCorrelativeScanMatcherOptions options_;
};

}  // namespace cairn::mapping
