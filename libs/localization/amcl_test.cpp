#include <cmath>
#include <random>
#include <vector>

#include "core/angles.h"
#include "localization/amcl.h"
#include "localization/testing_map.h"
#include "testing/catch.h"

namespace cairn::localization {
namespace {

const Pose2 kLaserMount(0.1, 0.0, 0.0);

// Drives the route with noisy odometry, feeding a scan at every pose; returns the
// position error at each step.
struct Drive {
  Drive(const LocalizationMap& map_in, Localizer& localizer_in) : map(map_in), localizer(localizer_in) {}
  const LocalizationMap& map;
  Localizer& localizer;
  std::mt19937_64 rng{7};
  Pose2 T_odom_base;
  Pose2 previous_truth;
  bool started = false;
  BeamSelectionOptions beams;

  double step(const Pose2& truth) {
    if (started) {
      // Odometry: the true increment with 2% scale noise on translation and rotation.
      const Pose2 delta = previous_truth.between(truth);
      std::normal_distribution<double> noise(1.0, 0.02);
      T_odom_base = T_odom_base * Pose2(delta.x() * noise(rng), delta.y() * noise(rng), delta.yaw() * noise(rng));
    }
    started = true;
    previous_truth = truth;
    const LaserScan scan = testing::simulateScan(map, truth, kLaserMount, 0.02, rng);
    localizer.addScan(0, T_odom_base, selectBeams(scan, kLaserMount, beams));
    const LocalizationEstimate e = localizer.estimate();
    return (e.T_map_base.translation() - truth.translation()).norm();
  }
};

AmclOptions smallFilter() {
  AmclOptions o;
  o.min_particles = 200;
  o.max_particles = 2000;
  o.global_particles = 20000;
  return o;
}

TEST_CASE("AMCL converges from a uniform start on simulated scans and then tracks") {
  const LocalizationMap room = testing::makeRoom();
  Amcl amcl(smallFilter(), room, UpdateGate{0.2, 0.2});
  amcl.startGlobalLocalization();
  CHECK(amcl.status().state == LocalizerState::kGlobal);
  CHECK(amcl.status().num_particles == 20000);
  Drive drive(room, amcl);
  const auto route = testing::loopRoute(0.1, 2);
  double worst_late = 0.0;
  for (size_t i = 0; i < route.size(); ++i) {
    const double error = drive.step(route[i]);
    if (i > route.size() / 2) worst_late = std::max(worst_late, error);
  }
  CHECK(worst_late < 0.2);
  const LocalizerStatus s = amcl.status();
  CHECK(s.state == LocalizerState::kTracking);
  CHECK_FALSE(s.lost);
  CHECK(s.num_particles < 2000);  // KLD shrank the set once it converged
  CHECK(s.num_particles >= 200);
  CHECK(s.num_updates > 50);
  CHECK(s.num_updates < s.num_scans);  // gated by distance and angle
  const LocalizationEstimate e = amcl.estimate();
  CHECK(e.valid);
  CHECK(e.covariance(0, 0) < 0.05);
  CHECK(e.covariance(0, 0) > 0.0);
}

TEST_CASE("AMCL with the beam model tracks from an initial pose") {
  const LocalizationMap room = testing::makeRoom();
  AmclOptions o = smallFilter();
  o.sensor.model = "beam";
  o.max_particles = 150;
  o.min_particles = 100;
  Amcl amcl(o, room, UpdateGate{0.2, 0.2});
  const auto route = testing::loopRoute(0.1, 1);
  const Pose2 guess(route[0].x() + 0.3, route[0].y() - 0.2, route[0].yaw() + 0.1);
  REQUIRE(amcl.setInitialPose(guess, Eigen::Vector3d(0.1, 0.1, 0.03).asDiagonal()));
  Drive drive(room, amcl);
  drive.beams.max_beams = 30;  // a ray cast per beam and particle
  double worst_late = 0.0;
  for (size_t i = 0; i < route.size(); ++i) {
    const double error = drive.step(route[i]);
    if (i > 40) worst_late = std::max(worst_late, error);
  }
  CHECK(worst_late < 0.25);
}

TEST_CASE("AMCL recovers after a kidnap: random particles come in and the pose is found again") {
  const LocalizationMap room = testing::makeRoom();
  Amcl amcl(smallFilter(), room, UpdateGate{0.2, 0.2});
  const auto route = testing::loopRoute(0.1, 4);
  REQUIRE(amcl.setInitialPose(route[0], Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal()));
  Drive drive(room, amcl);
  size_t i = 0;
  for (; i < route.size() / 4; ++i) drive.step(route[i]);
  REQUIRE(drive.step(route[i]) < 0.2);
  // Augmented MCL may add a few random particles while tracking; a kidnap must add more.
  const int recoveries_before = amcl.status().num_recoveries;
  // The kidnap: the robot is carried half a loop on; odometry does not see it.
  const size_t jump = route.size() / 8;
  drive.previous_truth = route[i + jump];
  i += jump;
  bool went_lost = false;
  size_t recovered_at = 0;
  for (; i < route.size(); ++i) {
    const double error = drive.step(route[i]);
    went_lost = went_lost || amcl.status().lost;
    if (error < 0.2 && went_lost && recovered_at == 0) recovered_at = i;
    if (recovered_at && error > 0.3) recovered_at = 0;  // only a lasting recovery counts
  }
  CHECK(amcl.status().num_recoveries > recoveries_before);
  CHECK(went_lost);
  CHECK(recovered_at > 0);
  CHECK_FALSE(amcl.status().lost);
}

// Forward along the route's first straight, then back to the start with the same heading,
// a scan every 0.1 m; the odometry reports the back-up as forward motion (speed without
// its sign, as Freiburg 079's). Returns the largest position error on the way back.
double backUpWithUnsignedOdometry(Amcl& amcl) {
  const LocalizationMap& room = amcl.map();
  const auto route = testing::loopRoute(0.1, 1);
  size_t straight = 1;
  while (straight + 1 < route.size() && std::abs(angleDiff(route[straight + 1].yaw(), route[0].yaw())) < 1e-6) ++straight;
  std::vector<Pose2> path(route.begin(), route.begin() + static_cast<long>(straight) + 1);
  for (size_t i = straight; i-- > 0;) path.push_back(route[i]);
  REQUIRE(straight >= 20);  // at least 2 m forward and back
  REQUIRE(amcl.setInitialPose(path[0], Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal()));
  std::mt19937_64 rng(5);
  Pose2 T_odom_base;
  double worst_back = 0.0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const Pose2 delta = path[i - 1].between(path[i]);
      T_odom_base = T_odom_base * Pose2(std::abs(delta.x()), delta.y(), delta.yaw());
    }
    const LaserScan scan = testing::simulateScan(room, path[i], kLaserMount, 0.02, rng);
    const bool updated =
        amcl.addScan(static_cast<Utime>(i) * 100000, T_odom_base, selectBeams(scan, kLaserMount, BeamSelectionOptions{}));
    // Between updates the estimate follows the odometry, forward: only updates are scored.
    const double error = (amcl.estimate().T_map_base.translation() - path[i].translation()).norm();
    if (updated && i > straight) worst_back = std::max(worst_back, error);
    UNSCOPED_INFO("step " << i << (updated ? " update" : "") << " error " << error);
  }
  return worst_back;
}

TEST_CASE("AMCL takes the odometry step reversed when the scan says the robot backed up") {
  const LocalizationMap room = testing::makeRoom();
  AmclOptions o = smallFilter();
  o.reversed_odometry.enabled = false;
  Amcl unchecked(o, room, UpdateGate{0.2, 0.2});
  const double unchecked_error = backUpWithUnsignedOdometry(unchecked);
  o.reversed_odometry.enabled = true;
  Amcl checked(o, room, UpdateGate{0.2, 0.2});
  const double checked_error = backUpWithUnsignedOdometry(checked);
  CHECK(unchecked_error > 0.5);
  CHECK(checked_error < 0.2);
  CHECK(checked.numReversedOdometry() >= 8);  // at least 2 m back at the 0.2 m gate: 10 updates
  CHECK(unchecked.numReversedOdometry() == 0);
}

TEST_CASE("AMCL's reversed-odometry check leaves odometry that is right alone") {
  const LocalizationMap room = testing::makeRoom();
  AmclOptions o = smallFilter();
  o.reversed_odometry.enabled = true;
  Amcl amcl(o, room, UpdateGate{0.2, 0.2});
  const auto route = testing::loopRoute(0.1, 1);
  REQUIRE(amcl.setInitialPose(route[0], Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal()));
  Drive drive(room, amcl);
  double worst = 0.0;
  for (const Pose2& truth : route) worst = std::max(worst, drive.step(truth));
  CHECK(worst < 0.2);
  CHECK(amcl.status().num_updates > 50);
  CHECK(amcl.numReversedOdometry() == 0);
}

TEST_CASE("AMCL rejects bad initial poses and empty scans, keeping the last good pose as stale") {
  const LocalizationMap room = testing::makeRoom();
  Amcl amcl(smallFilter(), room, UpdateGate{0.2, 0.2});
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal();
  CHECK_FALSE(amcl.setInitialPose(Pose2(std::nan(""), 1.0, 0.0), cov));
  CHECK(amcl.status().last_problem == "initial pose rejected: not finite");
  CHECK_FALSE(amcl.setInitialPose(Pose2(40.0, 1.0, 0.0), cov));
  CHECK_FALSE(amcl.setInitialPose(Pose2(4.05, 2.0, 0.0), cov));  // inside the inner wall
  CHECK(amcl.status().last_problem == "initial pose rejected: not in the map's free space");
  CHECK_FALSE(amcl.setInitialPose(Pose2(2.0, 2.0, 0.0), Eigen::Matrix3d::Constant(std::nan(""))));
  CHECK(amcl.status().num_rejected_initial_poses == 4);
  CHECK(amcl.status().state == LocalizerState::kUninitialized);
  CHECK_FALSE(amcl.estimate().valid);

  REQUIRE(amcl.setInitialPose(Pose2(2.0, 6.0, 0.0), cov));
  std::mt19937_64 rng(1);
  const LaserScan good = testing::simulateScan(room, Pose2(2.0, 6.0, 0.0), kLaserMount, 0.01, rng);
  CHECK(amcl.addScan(1, Pose2(), selectBeams(good, kLaserMount, BeamSelectionOptions{})));
  const Pose2 before = amcl.estimate().T_map_base;
  LaserScan bad = good;
  for (float& r : bad.ranges_m) r = std::nanf("");
  CHECK_FALSE(amcl.addScan(2, Pose2(), selectBeams(bad, kLaserMount, BeamSelectionOptions{})));
  const LocalizationEstimate e = amcl.estimate();
  CHECK(e.stale);
  CHECK(e.T_map_base.isApprox(before, 1e-12));
  CHECK(amcl.status().num_bad_scans == 1);
  CHECK(amcl.status().last_problem == "scan has no valid beams");
  CHECK(amcl.addScan(3, Pose2(0.3, 0.0, 0.0), selectBeams(good, kLaserMount, BeamSelectionOptions{})));
  CHECK_FALSE(amcl.estimate().stale);
}

TEST_CASE("AMCL options built in code with an out-of-range value get options::Error") {
  AmclOptions options = smallFilter();
  options.min_particles = 0;
  CHECK_THROWS_AS(Amcl(options, testing::makeRoom(), UpdateGate{0.2, 0.2}), options::Error);
}

}  // namespace
}  // namespace cairn::localization
