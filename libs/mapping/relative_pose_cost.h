#pragma once

#include <ceres/sized_cost_function.h>
#include <Eigen/Core>

#include "core/pose2.h"

namespace cairn::mapping {

// The SE(2) relative-pose residual of sparse pose adjustment, with analytic Jacobians.
// Parameters are poses (x, y, yaw) of frames i and j; the error is T_ij^-1 * T_i^-1 * T_j
// as (x, y, yaw) (g2o's EDGE_SE2 error), weighted by a square-root information matrix.
class RelativePoseCost : public ceres::SizedCostFunction<3, 3, 3> {
 public:
  RelativePoseCost(const Pose2& T_i_j, const Eigen::Matrix3d& sqrt_information)
      : T_i_j_(T_i_j), sqrt_information_(sqrt_information) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

  // The unweighted error and its Jacobians, for tests and other solvers.
  static Eigen::Vector3d error(const Pose2& T_i_j, const Eigen::Vector3d& pose_i, const Eigen::Vector3d& pose_j,
                               Eigen::Matrix3d* J_i = nullptr, Eigen::Matrix3d* J_j = nullptr);

 private:
  Pose2 T_i_j_;
  Eigen::Matrix3d sqrt_information_;
};

}  // namespace cairn::mapping
