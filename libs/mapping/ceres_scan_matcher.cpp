#include "mapping/ceres_scan_matcher.h"

#include "mapping/occupied_space_cost.h"

namespace cairn::mapping {
namespace {

// Pulls (x, y) toward a target and yaw toward an angle.
struct PriorCost {
  Eigen::Vector2d target_translation;
  double target_yaw;
  double translation_weight;
  double rotation_weight;
  template <class T> bool operator()(const T* const pose, T* residual) const {
    residual[0] = translation_weight * (pose[0] - target_translation.x());
    residual[1] = translation_weight * (pose[1] - target_translation.y());
    residual[2] = rotation_weight * (pose[2] - target_yaw);
    return true;
  }
};

}  // namespace

CeresScanMatchResult CeresScanMatcher::match(const Eigen::Vector2d& target_translation,
                                             const Pose2& initial_T_grid_node, const PointCloud& points_node,
                                             const ProbabilityGrid& grid) const {
  CeresScanMatchResult result;
  result.T_grid_node = initial_T_grid_node;
  if (points_node.empty()) return result;
  double pose[3] = {initial_T_grid_node.x(), initial_T_grid_node.y(), initial_T_grid_node.yaw()};
  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(OccupiedSpaceCost::create(options_.occupied_space_weight, points_node, grid), nullptr,
                           pose);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<PriorCost, 3, 3>(new PriorCost{
          target_translation, initial_T_grid_node.yaw(), options_.translation_weight, options_.rotation_weight}),
      nullptr, pose);
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options_.max_num_iterations;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  result.T_grid_node = Pose2(pose[0], pose[1], pose[2]);
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.iterations = static_cast<int>(summary.iterations.size());
  return result;
}

}  // namespace cairn::mapping
