#include "landmarks/range_bearing.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"
#include "testing/numerical_jacobian.h"

namespace cairn::landmarks {
namespace {

const Pose2 kMounts[] = {Pose2(0, 0, 0), Pose2(3.78, 0.5, 0.0), Pose2(-0.2, 0.1, 0.3)};

Eigen::Vector2d observeVector(const Eigen::Vector3d& x, const Pose2& mount, const Eigen::Vector2d& p) {
  return observe(Pose2(x.x(), x.y(), x.z()), mount, p).vector();
}

}  // namespace

TEST_CASE("a landmark straight ahead of an offset sensor is seen at the offset-corrected range") {
  const Pose2 T_world_base(1.0, 2.0, kPi / 2);
  const Pose2 T_base_sensor(0.5, 0.0, 0.0);  // half a metre ahead: at (1, 2.5) in the world
  const RangeBearing z = observe(T_world_base, T_base_sensor, Eigen::Vector2d(1.0, 6.5));
  CHECK(z.range_m == Approx(4.0));
  CHECK(z.bearing_rad == Approx(0.0).margin(1e-12));
  // A sensor turned 90 degrees left sees the same landmark at -90 degrees.
  const RangeBearing turned = observe(T_world_base, Pose2(0.5, 0.0, kPi / 2), Eigen::Vector2d(1.0, 6.5));
  CHECK(turned.bearing_rad == Approx(-kPi / 2));
}

TEST_CASE("range-bearing Jacobians match central differences for offset and rotated mounts") {
  const Eigen::Vector3d x(2.0, -1.0, 0.7);
  const Eigen::Vector2d p(6.0, 3.0);
  for (const Pose2& mount : kMounts) {
    RangeBearingJacobians J;
    observe(Pose2(x.x(), x.y(), x.z()), mount, p, &J);
    const auto Jx = testing::numericalJacobian<2, 3>([&](const Eigen::Vector3d& xi) { return observeVector(xi, mount, p); }, x);
    const auto Jp = testing::numericalJacobian<2, 2>([&](const Eigen::Vector2d& pi) { return observeVector(x, mount, pi); }, p);
    CHECK((J.H_pose - Jx).cwiseAbs().maxCoeff() < 1e-7);
    CHECK((J.H_landmark - Jp).cwiseAbs().maxCoeff() < 1e-7);
  }
}

TEST_CASE("the inverse observation places the landmark that was observed, with matching Jacobians") {
  const Eigen::Vector3d x(-3.0, 4.0, -2.5);
  for (const Pose2& mount : kMounts) {
    const Pose2 T(x.x(), x.y(), x.z());
    const Eigen::Vector2d p(-8.0, 1.5);
    const RangeBearing z = observe(T, mount, p);
    CHECK((landmarkFrom(T, mount, z) - p).norm() < 1e-9);
    InverseJacobians G;
    landmarkFrom(T, mount, z, &G);
    const auto Gx = testing::numericalJacobian<2, 3>(
        [&](const Eigen::Vector3d& xi) { return landmarkFrom(Pose2(xi.x(), xi.y(), xi.z()), mount, z); }, x);
    const auto Gz = testing::numericalJacobian<2, 2>(
        [&](const Eigen::Vector2d& zi) { return landmarkFrom(T, mount, RangeBearing{zi.x(), zi.y()}); }, z.vector());
    CHECK((G.G_pose - Gx).cwiseAbs().maxCoeff() < 1e-7);
    CHECK((G.G_observation - Gz).cwiseAbs().maxCoeff() < 1e-7);
  }
}

TEST_CASE("the bearing innovation wraps across the back of the sensor") {
  const Eigen::Vector2d nu = innovation({5.0, kPi - 0.01}, {4.5, -kPi + 0.01});
  CHECK(nu.x() == Approx(0.5));
  CHECK(nu.y() == Approx(-0.02));
}

TEST_CASE("a landmark at the sensor itself has zero Jacobians instead of NaN") {
  RangeBearingJacobians J;
  const RangeBearing z = observe(Pose2(1, 1, 0), Pose2(0, 0, 0), Eigen::Vector2d(1, 1), &J);
  CHECK(z.range_m == 0.0);
  CHECK(J.H_pose.allFinite());
  CHECK(J.H_landmark.isZero());
}

}  // namespace cairn::landmarks
