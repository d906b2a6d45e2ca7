// The odometry filter: odometry carries the pose between marker poses, marker poses
// correct it, a bad one makes no jump, agreeing ones restart it; the odometry model.

#include <cmath>

#include "markers/odometry_filter.h"
#include "markers/odometry_model.h"
#include "testing/catch.h"

namespace cairn::markers {
namespace {

const Eigen::Matrix3d kMarkerCovariance = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();

// A robot driving a circle of radius 0.5 m, 1 cm per step.
Pose2 circle(int step) {
  const double a = 0.02 * step;
  return Pose2(0.85 + 0.5 * std::sin(a), 0.6 - 0.5 * std::cos(a), a);
}

double distance(const Pose2& a, const Pose2& b) { return (a.translation() - b.translation()).norm(); }

struct Drive {
  OdometryFilter filter{OdometryFilterOptions{}};
  OdometryModel odometry;
  std::vector<Pose2> T_odom_base;  // per step
  explicit Drive(OdometryNoise noise) : odometry(noise, 7) {}
  void step(int k) {
    T_odom_base.push_back(odometry.step(circle(k)));
    REQUIRE(filter.addOdometry(T_odom_base.back()));
  }
  OdometryFilter::Update marker(int k, const Pose2& pose) {
    OdometryFilter::Update update;
    REQUIRE(filter.addMarkerPose(pose, kMarkerCovariance, T_odom_base[static_cast<size_t>(k)], &update));
    return update;
  }
};

}  // namespace

TEST_CASE("the first pose waits for agreeing marker poses, then odometry carries it and markers correct it") {
  OdometryNoise noise;
  noise.scale_error = 0.03;
  noise.yaw_drift_rad_per_m = 0.05;
  Drive drive(noise);
  for (int k = 0; k < 3; ++k) {
    drive.step(k);
    CHECK(drive.marker(k, circle(k)) == (k < 2 ? OdometryFilter::Update::kWaiting : OdometryFilter::Update::kStarted));
  }
  REQUIRE(drive.filter.valid());
  CHECK(distance(drive.filter.T_map_base(), circle(2)) < 1e-6);
  // 100 steps (1 m) on odometry alone: the error grows, and so does the covariance.
  for (int k = 3; k < 103; ++k) drive.step(k);
  const double drifted = distance(drive.filter.T_map_base(), circle(102));
  CHECK(drifted > 0.02);
  CHECK(drive.filter.covariance()(0, 0) + drive.filter.covariance()(1, 1) > 1e-4);
  CHECK(drive.filter.T_map_odom().isApprox(drive.filter.T_map_base() * drive.T_odom_base.back().inverse(), 1e-9));
  // A marker pose taken 5 steps ago (latency) pulls the estimate back to the truth.
  CHECK(drive.marker(97, circle(97)) == OdometryFilter::Update::kCorrected);
  CHECK(distance(drive.filter.T_map_base(), circle(102)) < 0.1 * drifted);
  CHECK(drive.filter.corrections() == 1);
}

TEST_CASE("a marker pose far from the filter makes no jump and agreeing ones restart it (the robot was moved)") {
  Drive drive(OdometryNoise{});
  for (int k = 0; k < 3; ++k) {
    drive.step(k);
    drive.marker(k, circle(k));
  }
  drive.step(3);
  const Pose2 before = drive.filter.T_map_base();
  // A wrong marker id: a pose 30 cm off.
  CHECK(drive.marker(3, circle(3) * Pose2(0.3, 0.0, 0.0)) == OdometryFilter::Update::kRejected);
  CHECK(drive.filter.T_map_base().isApprox(before));
  CHECK(drive.filter.rejected() == 1);
  // Kidnapped: from now on the markers say the robot is 0.4 m away, consistently.
  const Pose2 kidnap(0.0, 0.4, 0.5);
  OdometryFilter::Update update = OdometryFilter::Update::kRejected;
  for (int k = 4; k < 7; ++k) {
    drive.step(k);
    update = drive.marker(k, kidnap * circle(k));
    if (k < 6) CHECK(update == OdometryFilter::Update::kRejected);
  }
  CHECK(update == OdometryFilter::Update::kStarted);
  CHECK(drive.filter.resets() == 1);
  CHECK(distance(drive.filter.T_map_base(), kidnap * circle(6)) < 1e-6);
}

TEST_CASE("non-finite odometry, marker poses and initial poses are ignored") {
  OdometryFilter filter{OdometryFilterOptions{}};
  OdometryFilter::Update update;
  CHECK(!filter.addMarkerPose(Pose2(), kMarkerCovariance, Pose2(), &update));  // no odometry yet
  CHECK(!filter.reset(Pose2(), kMarkerCovariance));
  CHECK(!filter.addOdometry(Pose2(NAN, 0.0, 0.0)));
  CHECK(filter.addOdometry(Pose2()));
  CHECK(!filter.addMarkerPose(Pose2(0.0, NAN, 0.0), kMarkerCovariance, Pose2(), &update));
  Eigen::Matrix3d bad = kMarkerCovariance;
  bad(1, 1) = NAN;
  CHECK(!filter.addMarkerPose(Pose2(), bad, Pose2(), &update));
  CHECK(!filter.valid());
  CHECK(filter.reset(Pose2(0.5, 0.5, 0.0), kMarkerCovariance));
  CHECK(filter.valid());
}

TEST_CASE("the odometry model follows the true motion exactly without noise and repeats from its seed") {
  OdometryModel exact(OdometryNoise{}, 1);
  const Pose2 start = circle(0);
  for (int k = 0; k < 50; ++k) {
    const Pose2 T_odom_base = exact.step(circle(k));
    CHECK((start * T_odom_base).isApprox(circle(k), 1e-9));
  }
  OdometryNoise noise;
  noise.sigma_xy_per_sqrt_m = 0.01;
  noise.scale_error = 0.02;
  OdometryModel a(noise, 3), b(noise, 3);
  Pose2 pa, pb;
  for (int k = 0; k < 50; ++k) {
    pa = a.step(circle(k));
    pb = b.step(circle(k));
  }
  CHECK(pa.isApprox(pb, 0.0));
  CHECK(!(start * pa).isApprox(circle(49), 1e-3));
}

}  // namespace cairn::markers
