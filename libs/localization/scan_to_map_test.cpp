#include <cmath>
#include <random>

#include "localization/scan_to_map.h"
#include "localization/testing_map.h"
#include "testing/catch.h"

namespace cairn::localization {
namespace {

const Pose2 kLaserMount(0.1, 0.0, 0.0);

ScanBeams beamsAt(const LocalizationMap& map, const Pose2& truth, std::mt19937_64& rng) {
  BeamSelectionOptions options;
  options.max_beams = 180;
  return selectBeams(testing::simulateScan(map, truth, kLaserMount, 0.01, rng), kLaserMount, options);
}

TEST_CASE("scan-to-map tracks the route from an initial pose with drifting odometry") {
  const LocalizationMap room = testing::makeRoom();
  ScanToMap localizer(ScanToMapOptions{}, room, UpdateGate{0.2, 0.2});
  const auto route = testing::loopRoute(0.1, 1);
  REQUIRE(localizer.setInitialPose(Pose2(route[0].x() + 0.1, route[0].y(), route[0].yaw()),
                                   Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal()));
  std::mt19937_64 rng(2);
  // Odometry with a 3% scale error: scan matching must keep correcting it.
  Pose2 T_odom_base;
  double worst = 0.0;
  for (size_t i = 0; i < route.size(); ++i) {
    if (i > 0) {
      const Pose2 d = route[i - 1].between(route[i]);
      T_odom_base = T_odom_base * Pose2(1.03 * d.x(), 1.03 * d.y(), 1.03 * d.yaw());
    }
    localizer.addScan(static_cast<Utime>(i), T_odom_base, beamsAt(room, route[i], rng));
    if (i > 5) worst = std::max(worst, (localizer.estimate().T_map_base.translation() - route[i].translation()).norm());
  }
  CHECK(worst < 0.1);
  CHECK(localizer.status().state == LocalizerState::kTracking);
  CHECK(localizer.status().score > 0.5);
  const Eigen::Matrix3d cov = localizer.estimate().covariance;
  CHECK(cov(0, 0) > 0.0);
  CHECK(cov(0, 0) < 0.01);
}

TEST_CASE("scan-to-map finds the pose with no initial guess and relocalizes after a kidnap") {
  const LocalizationMap room = testing::makeRoom();
  ScanToMapOptions options;
  options.lost_after_poor_matches = 2;
  ScanToMap localizer(options, room, UpdateGate{0.1, 0.1});
  localizer.startGlobalLocalization();
  std::mt19937_64 rng(3);
  const Pose2 truth(3.0, 6.5, -0.7);
  CHECK(localizer.addScan(1, Pose2(), beamsAt(room, truth, rng)));
  CHECK(localizer.status().state == LocalizerState::kTracking);
  CHECK((localizer.estimate().T_map_base.translation() - truth.translation()).norm() < 0.1);

  // Carried to another room without odometry noticing: poor matches, lost, found again.
  const Pose2 carried(10.5, 1.0, 1.7);
  int scans = 0;
  Pose2 now = carried;
  while (scans < 10 && (localizer.estimate().T_map_base.translation() - now.translation()).norm() > 0.1) {
    ++scans;
    now = carried * Pose2(0.2 * scans, 0.0, 0.0);
    localizer.addScan(2 + scans, Pose2(0.2 * scans, 0.0, 0.0), beamsAt(room, now, rng));
  }
  CHECK(localizer.status().num_recoveries == 1);
  CHECK(localizer.status().state == LocalizerState::kTracking);
  CHECK(scans <= 4);
}

TEST_CASE("scan-to-map rejects bad initial poses and empty scans") {
  const LocalizationMap room = testing::makeRoom();
  ScanToMap localizer(ScanToMapOptions{}, room, UpdateGate{0.1, 0.1});
  CHECK_FALSE(localizer.setInitialPose(Pose2(2.0, std::numeric_limits<double>::infinity(), 0.0),
                                       Eigen::Matrix3d::Identity()));
  CHECK_FALSE(localizer.setInitialPose(Pose2(-5.0, 2.0, 0.0), Eigen::Matrix3d::Identity()));
  CHECK(localizer.status().num_rejected_initial_poses == 2);
  CHECK_FALSE(localizer.addScan(1, Pose2(), ScanBeams{}));  // uninitialized: ignored
  REQUIRE(localizer.setInitialPose(Pose2(2.0, 2.0, 0.0), Eigen::Matrix3d::Identity() * 0.01));
  CHECK_FALSE(localizer.addScan(2, Pose2(), ScanBeams{}));
  CHECK(localizer.status().num_bad_scans == 1);
  CHECK(localizer.estimate().stale);
  CHECK(localizer.estimate().T_map_base.isApprox(Pose2(2.0, 2.0, 0.0)));
}

TEST_CASE("scan-to-map anchors an initial pose set before any scan at the first scan's odometry") {
  const LocalizationMap room = testing::makeRoom();
  ScanToMap localizer(ScanToMapOptions{}, room, UpdateGate{0.1, 0.1});
  REQUIRE(localizer.setInitialPose(Pose2(2.0, 2.0, 0.0), Eigen::Matrix3d::Identity() * 0.01));
  std::mt19937_64 rng(4);
  const Pose2 T_odom_start(5.0, -3.0, 1.0);  // real odometry rarely starts at the origin
  localizer.addScan(1, T_odom_start, beamsAt(room, Pose2(2.0, 2.0, 0.0), rng));
  CHECK((localizer.estimate().T_map_base.translation() - Eigen::Vector2d(2.0, 2.0)).norm() < 0.05);
  CHECK(localizer.status().state == LocalizerState::kTracking);
  localizer.addScan(2, T_odom_start * Pose2(0.3, 0.0, 0.0), beamsAt(room, Pose2(2.3, 2.0, 0.0), rng));
  CHECK((localizer.estimate().T_map_base.translation() - Eigen::Vector2d(2.3, 2.0)).norm() < 0.05);
  CHECK(localizer.status().num_recoveries == 0);
}

}  // namespace
}  // namespace cairn::localization
