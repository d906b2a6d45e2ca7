#include "landmarks/pose_increment.h"

#include "testing/catch.h"
#include "testing/numerical_jacobian.h"

namespace cairn::landmarks {

TEST_CASE("composing an increment agrees with Pose2 and has the Jacobians of central differences") {
  const Eigen::Vector3d x(1.0, -2.0, 2.9), u(0.3, -0.05, 0.4);
  const IncrementJacobians J = composeIncrement(Pose2(x.x(), x.y(), x.z()), Pose2(u.x(), u.y(), u.z()));
  CHECK(Pose2(J.pose.x(), J.pose.y(), J.pose.yaw()).isApprox(Pose2(x.x(), x.y(), x.z()) * Pose2(u.x(), u.y(), u.z()), 1e-12));
  auto f = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Pose2 p = composeIncrement(Pose2(a.x(), a.y(), a.z()), Pose2(b.x(), b.y(), b.z())).pose;
    // Unwrapped: the yaw is a.z + b.z, smooth across pi.
    return Eigen::Vector3d(p.x(), p.y(), a.z() + b.z());
  };
  const auto Fx = testing::numericalJacobian<3, 3>([&](const Eigen::Vector3d& a) { return f(a, u); }, x);
  const auto Wu = testing::numericalJacobian<3, 3>([&](const Eigen::Vector3d& b) { return f(x, b); }, u);
  CHECK((J.F - Fx).cwiseAbs().maxCoeff() < 1e-8);
  CHECK((J.W - Wu).cwiseAbs().maxCoeff() < 1e-8);
}

}  // namespace cairn::landmarks
