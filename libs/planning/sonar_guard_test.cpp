#include "planning/sonar_guard.h"

#include <cmath>
#include <limits>

#include "testing/catch.h"

namespace cairn::planning {
namespace {

// One sonar at the front of a 0.2 m robot, looking ahead with a 25 degree cone.
SonarEcho front(double range_m) { return {{0.2, 0.0}, 0.0, 25.0 * M_PI / 180.0, range_m}; }

}  // namespace

TEST_CASE("an echo the lidar does not explain slows the robot and stops it near the obstacle") {
  SonarGuard guard(SonarGuardOptions{}, 0.2);
  guard.setEchoes({front(0.6)}, 1.0);
  const auto unseen = guard.unseen({}, 1.0);
  REQUIRE(unseen.size() == 1);
  CHECK(unseen[0].x() == Approx(0.8));
  std::string reason;
  // 0.6 m from the robot's edge: between the stop (0.25) and the slow (1.0) distance.
  const Twist slowed = guard.limit({0.5, 0.3}, unseen, &reason);
  CHECK(slowed.vx_mps == Approx(0.5 * (0.6 - 0.25) / 0.75));
  CHECK(slowed.yaw_rate_radps == 0.3);
  CHECK(reason == "sonar: an obstacle the lidar does not see 0.6 m ahead");
  guard.setEchoes({front(0.2)}, 1.1);
  CHECK(guard.limit({0.5, 0.0}, guard.unseen({}, 1.1), nullptr).vx_mps == 0.0);
  // Backing away from it is not limited.
  reason.clear();
  CHECK(guard.limit({-0.2, 0.0}, guard.unseen({}, 1.1), &reason).vx_mps == -0.2);
  CHECK(reason.empty());
}

TEST_CASE("an echo the lidar sees too is left to the costmap") {
  SonarGuard guard(SonarGuardOptions{}, 0.2);
  guard.setEchoes({front(0.6)}, 1.0);
  // A scan point straight ahead at the echo's range, and one beside the cone.
  CHECK(guard.unseen({{0.8, 0.0}}, 1.0).empty());
  CHECK(guard.unseen({{0.85, 0.05}}, 1.0).empty());
  CHECK(guard.unseen({{0.3, 1.0}}, 1.0).size() == 1);
  // A point beyond the echo (lidar through glass to the wall behind) does not explain it.
  CHECK(guard.unseen({{3.0, 0.0}}, 1.0).size() == 1);
}

TEST_CASE("no echo, an echo beside the path or a stale reading change nothing") {
  SonarGuardOptions options;
  SonarGuard guard(options, 0.2);
  guard.setEchoes({front(std::numeric_limits<double>::infinity()), {{0.0, 0.2}, M_PI / 2, 0.4, 0.3}}, 1.0);
  const auto unseen = guard.unseen({}, 1.0);
  REQUIRE(unseen.size() == 1);  // the side echo only
  CHECK(guard.limit({0.5, 0.0}, unseen, nullptr).vx_mps == 0.5);
  guard.setEchoes({front(0.3)}, 1.0);
  CHECK(guard.unseen({}, 1.0 + options.timeout_s + 0.01).empty());
  options.enabled = false;
  SonarGuard off(options, 0.2);
  off.setEchoes({front(0.3)}, 1.0);
  CHECK(off.unseen({}, 1.0).empty());
}

TEST_CASE("sonar guard options are checked where the guard is built") {
  SonarGuardOptions options;
  options.stop_distance_m = 1.0;
  options.slow_distance_m = 0.5;
  CHECK_THROWS_AS(SonarGuard(options, 0.2), options::Error);
}

}  // namespace cairn::planning
