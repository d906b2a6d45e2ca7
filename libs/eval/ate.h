#pragma once

// Absolute trajectory error: the estimate is aligned to the ground truth by the SE(2)
// transform that minimises the squared position errors (closed form, Umeyama without
// scale), then the remaining position and heading errors are summarised.

#include "eval/error_stats.h"
#include "eval/trajectory_lookup.h"
#include "io/stamped_pose.h"

namespace cairn::eval {

struct AteResult {
  Pose2 T_gt_est;            // the alignment applied to the estimate
  double rmse_m = 0;         // translational RMSE after alignment
  ErrorStats translation_m;  // per-pose position errors after alignment
  double rmse_rot_deg = 0;
  size_t used = 0;
  size_t missing = 0;  // estimate stamps with no ground truth within the tolerance
};

// Least-squares T_a_b with a_i ~ T_a_b * b_i; needs at least two distinct points.
Pose2 alignSE2(const std::vector<Eigen::Vector2d>& points_a, const std::vector<Eigen::Vector2d>& points_b);

AteResult evaluateAte(const io::Trajectory& estimate, const io::Trajectory& ground_truth, const LookupOptions& lookup);

}  // namespace cairn::eval
