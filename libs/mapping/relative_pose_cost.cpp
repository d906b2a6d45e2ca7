#include "mapping/relative_pose_cost.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/angles.h"

namespace cairn::mapping {

Eigen::Vector3d RelativePoseCost::error(const Pose2& T_i_j, const Eigen::Vector3d& pose_i,
                                        const Eigen::Vector3d& pose_j, Eigen::Matrix3d* J_i, Eigen::Matrix3d* J_j) {
  const double c = std::cos(pose_i.z());
  const double s = std::sin(pose_i.z());
  Eigen::Matrix2d R_i_T;
  R_i_T << c, s, -s, c;
  const Eigen::Matrix2d R_ij_T = T_i_j.rotation().transpose();
  const Eigen::Vector2d d = R_i_T * (pose_j.head<2>() - pose_i.head<2>());
  Eigen::Vector3d e;
  e.head<2>() = R_ij_T * (d - T_i_j.translation());
  e.z() = wrapAngle(pose_j.z() - pose_i.z() - T_i_j.yaw());
  if (J_i) {
    J_i->setZero();
    J_i->topLeftCorner<2, 2>() = -R_ij_T * R_i_T;
    J_i->block<2, 1>(0, 2) = R_ij_T * Eigen::Vector2d(d.y(), -d.x());
    (*J_i)(2, 2) = -1.0;
  }
  if (J_j) {
    J_j->setZero();
    J_j->topLeftCorner<2, 2>() = R_ij_T * R_i_T;
    (*J_j)(2, 2) = 1.0;
  }
  return e;
}

bool RelativePoseCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> pose_i(parameters[0]);
  const Eigen::Map<const Eigen::Vector3d> pose_j(parameters[1]);
  Eigen::Matrix3d J_i;
  Eigen::Matrix3d J_j;
  const bool want = jacobians != nullptr;
  const Eigen::Vector3d e = error(T_i_j_, pose_i, pose_j, want ? &J_i : nullptr, want ? &J_j : nullptr);
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = sqrt_information_ * e;
  if (!want) return true;
  using RowMajor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const Eigen::Matrix3d* J[2] = {&J_i, &J_j};
  for (int k = 0; k < 2; ++k) {
    if (!jacobians[k]) continue;
    Eigen::Map<RowMajor> out(jacobians[k]);
    out = sqrt_information_ * *J[k];
  }
  return true;
}

}  // namespace cairn::mapping
