#include "mapping/relative_pose_cost.h"

#include "testing/catch.h"
#include "testing/numerical_jacobian.h"

namespace cairn::mapping {

TEST_CASE("relative pose residual Jacobians match numerical ones") {
  const Pose2 T_i_j(0.8, -0.3, 0.7);
  const Eigen::Vector3d pose_i(1.0, 2.0, 0.4);
  const Eigen::Vector3d pose_j(1.5, 2.9, 1.3);
  Eigen::Matrix3d J_i;
  Eigen::Matrix3d J_j;
  RelativePoseCost::error(T_i_j, pose_i, pose_j, &J_i, &J_j);
  const auto numeric_i = cairn::testing::numericalJacobian<3, 3>(
      [&](const Eigen::Vector3d& x) { return RelativePoseCost::error(T_i_j, x, pose_j); }, pose_i);
  const auto numeric_j = cairn::testing::numericalJacobian<3, 3>(
      [&](const Eigen::Vector3d& x) { return RelativePoseCost::error(T_i_j, pose_i, x); }, pose_j);
  CHECK(J_i.isApprox(numeric_i, 1e-6));
  CHECK(J_j.isApprox(numeric_j, 1e-6));
}

TEST_CASE("relative pose residual is zero at the measurement and weighted by the sqrt information") {
  const Pose2 T_w_i(1.0, -1.0, 2.5);
  const Pose2 T_i_j(0.5, 0.2, -3.0);
  const Pose2 T_w_j = T_w_i * T_i_j;
  CHECK(RelativePoseCost::error(T_i_j, T_w_i.vector(), T_w_j.vector()).norm() < 1e-12);

  Eigen::Matrix3d sqrt_information;
  sqrt_information << 2, 1, 0, 0, 3, 0, 0, 0, 4;
  const RelativePoseCost cost(T_i_j, sqrt_information);
  const Eigen::Vector3d moved = T_w_j.vector() + Eigen::Vector3d(0.1, 0.0, 0.05);
  const double* parameters[] = {T_w_i.vector().data(), moved.data()};
  const Eigen::Vector3d pose_i = T_w_i.vector();
  parameters[0] = pose_i.data();
  Eigen::Vector3d residual;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> J_i;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> J_j;
  double* jacobians[] = {J_i.data(), J_j.data()};
  REQUIRE(cost.Evaluate(parameters, residual.data(), jacobians));
  Eigen::Matrix3d unweighted_J_j;
  const Eigen::Vector3d e = RelativePoseCost::error(T_i_j, pose_i, moved, nullptr, &unweighted_J_j);
  CHECK(residual.isApprox(sqrt_information * e));
  CHECK(Eigen::Matrix3d(J_j).isApprox(sqrt_information * unweighted_J_j));
}

}  // namespace cairn::mapping
