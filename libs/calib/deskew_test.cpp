#include "calib/deskew.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

// A base turning at 1 rad/s about its origin with the laser 0.2 m ahead; the sweep of 0.1 s
// sees fixed world points. After the de-skew every beam is where the laser at the
// sweep's odometry instant sees its point.
TEST_CASE("a sweep taken while turning is moved to its mid-sweep instant on the odometry clock") {
  constexpr double kRate = 1.0, kPeriod = 0.1;
  const Utime t0 = 10'000'000;
  sensors::PoseSource odometry;
  for (int k = 0; k <= 100; ++k) odometry.add(t0 - 500'000 + k * 10'000, Pose2(0.0, 0.0, kRate * (-0.5 + 0.01 * k)));
  const Pose2 T_base_laser(0.2, 0.0, 0.0);
  auto laserAt = [&](double t_s) { return Pose2(0.0, 0.0, kRate * t_s) * T_base_laser; };  // t_s since t0

  const double time_offset = 0.03;  // scan stamps run this far behind the odometry's
  LaserScan scan;
  scan.utime = t0 + secondsToUtime(time_offset);  // the first beam was captured at odometry time t0
  scan.range_min_m = 0.1f;
  scan.range_max_m = 20.0f;
  std::vector<Eigen::Vector2d> world;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    const double t = kPeriod * i / n;
    const Eigen::Vector2d p_world(5.0 * std::cos(0.15 * i), 5.0 * std::sin(0.15 * i) + 1.0);
    world.push_back(p_world);
    const Eigen::Vector2d p_laser = laserAt(t).inverse() * p_world;
    scan.ranges_m.push_back(static_cast<float>(p_laser.norm()));
    scan.angles_rad.push_back(static_cast<float>(std::atan2(p_laser.y(), p_laser.x())));
    scan.time_offset_s.push_back(static_cast<float>(t));
  }
  const double mid = 0.05;
  REQUIRE(deskewToMidSweep(&scan, odometry, T_base_laser, mid, time_offset));
  CHECK(scan.utime == t0 + secondsToUtime(mid));
  const Pose2 T_mid = laserAt(mid);
  for (int i = 0; i < n; ++i) {
    CHECK(scan.time_offset_s[static_cast<size_t>(i)] == 0.0f);
    const Eigen::Vector2d p =
        scan.ranges_m[static_cast<size_t>(i)] *
        Eigen::Vector2d(std::cos(scan.angles_rad[static_cast<size_t>(i)]), std::sin(scan.angles_rad[static_cast<size_t>(i)]));
    CHECK((T_mid * p - world[static_cast<size_t>(i)]).norm() < 1e-4);
  }
}

TEST_CASE("a sweep the odometry does not cover is left as it was") {
  sensors::PoseSource odometry;
  odometry.add(1'000'000, Pose2());
  odometry.add(1'100'000, Pose2(0.1, 0.0, 0.0));
  LaserScan scan;
  scan.utime = 1'080'000;
  scan.range_min_m = 0.1f;
  scan.range_max_m = 20.0f;
  scan.ranges_m = {1.0f, 2.0f};
  scan.angles_rad = {0.0f, 1.0f};
  scan.time_offset_s = {0.0f, 0.1f};  // the last beam is after the newest odometry
  const LaserScan before = scan;
  CHECK_FALSE(deskewToMidSweep(&scan, odometry, Pose2(), 0.05, 0.0));
  CHECK(scan.utime == before.utime);
  CHECK(scan.ranges_m == before.ranges_m);
}

}  // namespace
}  // namespace cairn::calib
