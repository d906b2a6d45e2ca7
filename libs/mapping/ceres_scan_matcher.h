#pragma once

#include "mapping/probability_grid.h"
#include "mapping/range_data.h"
#include "core/pose2.h"

namespace cairn::mapping {

// Cartographer's 2D local defaults: occupied space 1, translation 10, rotation 40.
struct CeresScanMatcherOptions {
  double occupied_space_weight = 1.0;
  double translation_weight = 10.0;
  double rotation_weight = 40.0;
  int max_num_iterations = 20;
  template <class V> void visit(V& v) {
    v("occupied_space_weight", occupied_space_weight, options::AtLeast(0.0));
    v("translation_weight", translation_weight, options::AtLeast(0.0));
    v("rotation_weight", rotation_weight, options::AtLeast(0.0));
    v("max_num_iterations", max_num_iterations, options::AtLeast(1));
  }
};

struct CeresScanMatchResult {
  Pose2 T_grid_node;
  bool converged = false;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
};

// Refines a pose by least squares on the bicubically interpolated free-space cost
// (1 - probability) under the scan points, pulled toward `target_translation` and the
// initial yaw by the translation and rotation weights.
class CeresScanMatcher {
 public:
  explicit CeresScanMatcher(const CeresScanMatcherOptions& options) : options_(options) {}

  CeresScanMatchResult match(const Eigen::Vector2d& target_translation, const Pose2& initial_T_grid_node,
                             const PointCloud& points_node, const ProbabilityGrid& grid) const;

 private:
  CeresScanMatcherOptions options_;
};

}  // namespace cairn::mapping
