#include "core/pose2.h"

#include <random>

#include "core/angles.h"
#include "testing/catch.h"
#include "testing/numerical_jacobian.h"

namespace cairn {
namespace {

Pose2 randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-5.0, 5.0);
  std::uniform_real_distribution<double> yaw(-kPi, kPi);
  return Pose2(xy(rng), xy(rng), yaw(rng));
}

// Body-frame difference log(a^-1 b), the retraction the Jacobians are defined with.
Eigen::Vector3d boxminus(const Pose2& b, const Pose2& a) { return a.between(b).log(); }

}  // namespace

TEST_CASE("Pose2 composes frames left to right") {
  const Pose2 T_map_odom(1.0, 2.0, kPi / 2);
  const Pose2 T_odom_base(1.0, 0.0, 0.0);
  const Pose2 T_map_base = T_map_odom * T_odom_base;
  CHECK(T_map_base.isApprox(Pose2(1.0, 3.0, kPi / 2)));
  const Eigen::Vector2d p_map = T_map_base * Eigen::Vector2d(1.0, 0.0);
  CHECK(p_map.x() == Approx(1.0));
  CHECK(p_map.y() == Approx(4.0));
}

TEST_CASE("Pose2 inverse and between are consistent") {
  std::mt19937 rng(7);
  for (int i = 0; i < 100; ++i) {
    const Pose2 a = randomPose(rng);
    const Pose2 b = randomPose(rng);
    CHECK((a * a.inverse()).isApprox(Pose2()));
    CHECK((a * a.between(b)).isApprox(b, 1e-9));
  }
}

TEST_CASE("Pose2 exp and log are inverse to each other") {
  std::mt19937 rng(11);
  for (int i = 0; i < 100; ++i) {
    const Pose2 a = randomPose(rng);
    CHECK(Pose2::exp(a.log()).isApprox(a, 1e-9));
  }
  // Near zero rotation the series branch must agree with the closed form.
  const Eigen::Vector3d small(0.3, -0.2, 1e-9);
  CHECK(Pose2::exp(small).isApprox(Pose2(0.3, -0.2, 1e-9), 1e-9));
  CHECK((Pose2::exp(small).log() - small).norm() < 1e-12);
}

TEST_CASE("Pose2 interpolation follows the geodesic") {
  const Pose2 a(0.0, 0.0, 0.0);
  const Pose2 b(2.0, 0.0, 0.0);
  CHECK(Pose2::interpolate(a, b, 0.5).isApprox(Pose2(1.0, 0.0, 0.0)));
  const Pose2 c(1.0, 1.0, kPi / 2);
  CHECK(Pose2::interpolate(a, c, 0.0).isApprox(a));
  CHECK(Pose2::interpolate(a, c, 1.0).isApprox(c, 1e-9));
  CHECK(Pose2::interpolate(a, c, 0.5).yaw() == Approx(kPi / 4));
  // Across the +-pi seam the short way is taken.
  const Pose2 d(0.0, 0.0, degToRad(170));
  const Pose2 e(0.0, 0.0, degToRad(-170));
  CHECK(std::abs(Pose2::interpolate(d, e, 0.5).yaw()) == Approx(kPi));
}

TEST_CASE("Pose2 analytic Jacobians match numerical ones") {
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Pose2 A = randomPose(rng);
    const Pose2 B = randomPose(rng);
    Eigen::Matrix3d J_A, J_B;

    Pose2::composeJacobians(A, B, &J_A, &J_B);
    const auto compose_A = [&](const Eigen::Vector3d& d) { return boxminus((A * Pose2::exp(d)) * B, A * B); };
    const auto compose_B = [&](const Eigen::Vector3d& d) { return boxminus(A * (B * Pose2::exp(d)), A * B); };
    CHECK((J_A - testing::numericalJacobian<3, 3>(compose_A, Eigen::Vector3d::Zero())).norm() < 1e-6);
    CHECK((J_B - testing::numericalJacobian<3, 3>(compose_B, Eigen::Vector3d::Zero())).norm() < 1e-6);

    const auto inv = [&](const Eigen::Vector3d& d) { return boxminus((A * Pose2::exp(d)).inverse(), A.inverse()); };
    CHECK((Pose2::inverseJacobian(A) - testing::numericalJacobian<3, 3>(inv, Eigen::Vector3d::Zero())).norm() < 1e-6);

    Pose2::betweenJacobians(A, B, &J_A, &J_B);
    const auto between_A = [&](const Eigen::Vector3d& d) { return boxminus((A * Pose2::exp(d)).between(B), A.between(B)); };
    const auto between_B = [&](const Eigen::Vector3d& d) { return boxminus(A.between(B * Pose2::exp(d)), A.between(B)); };
    CHECK((J_A - testing::numericalJacobian<3, 3>(between_A, Eigen::Vector3d::Zero())).norm() < 1e-6);
    CHECK((J_B - testing::numericalJacobian<3, 3>(between_B, Eigen::Vector3d::Zero())).norm() < 1e-6);

    const Eigen::Vector2d p(0.7, -1.3);
    const auto transform = [&](const Eigen::Vector3d& d) -> Eigen::Vector2d { return (A * Pose2::exp(d)) * p; };
    CHECK((A.transformJacobianPose(p) - testing::numericalJacobian<2, 3>(transform, Eigen::Vector3d::Zero())).norm() < 1e-6);
  }
}

}  // namespace cairn
