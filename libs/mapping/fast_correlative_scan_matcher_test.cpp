#include "mapping/fast_correlative_scan_matcher.h"

#include "core/angles.h"
#include "mapping/real_time_correlative_scan_matcher.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

struct Fixture {
  testing::World room = testing::makeRoom();
  testing::LidarModel lidar;
  ProbabilityGrid grid =
      testing::mapFromPoses(room, {Pose2(0, 0, 0), Pose2(-2.0, -1.5, 1.0), Pose2(2.5, 2.5, -2.0)}, lidar);
};

}  // namespace

TEST_CASE("branch and bound finds the global match from a far initial guess") {
  Fixture f;
  const Pose2 truth(-1.0, 0.5, 0.4);
  const PointCloud points = simulateScan(f.room, truth, f.lidar).returns;
  const Pose2 guess = Pose2(2.5, -2.0, 0.4 + degToRad(25.0));  // 4.3 m and 25 degrees off
  FastCorrelativeScanMatcherOptions options;
  const FastCorrelativeScanMatcher matcher(f.grid, options);
  const ScanMatchResult result = matcher.match(guess, points, 0.55);
  REQUIRE(result.found);
  CHECK((result.T_grid_node.translation() - truth.translation()).norm() < 0.06);
  CHECK(std::abs(angleDiff(result.T_grid_node.yaw(), truth.yaw())) < degToRad(1.0));
}

TEST_CASE("branch and bound agrees with exhaustive search and respects min score") {
  Fixture f;
  const Pose2 truth(0.7, -1.2, -2.5);
  const PointCloud points = simulateScan(f.room, truth, f.lidar).returns;
  const Pose2 guess = truth * Pose2(0.2, 0.15, degToRad(3.0));
  FastCorrelativeScanMatcherOptions options;
  options.linear_search_window_m = 0.3;
  options.angular_search_window_deg = 5.0;
  const ScanMatchResult fast = FastCorrelativeScanMatcher(f.grid, options).match(guess, points, 0.3);
  RealTimeCorrelativeScanMatcherOptions exhaustive;
  exhaustive.linear_search_window_m = 0.3;
  exhaustive.angular_search_window_deg = 5.0;
  exhaustive.translation_delta_cost_weight = 0.0;
  exhaustive.rotation_delta_cost_weight = 0.0;
  const ScanMatchResult slow = RealTimeCorrelativeScanMatcher(exhaustive).match(guess, points, f.grid);
  REQUIRE(fast.found);
  CHECK(fast.score == Approx(slow.score).margin(0.01));
  CHECK(fast.T_grid_node.isApprox(slow.T_grid_node, 0.051));
  CHECK_FALSE(FastCorrelativeScanMatcher(f.grid, options).match(guess, points, 0.99).found);
}

}  // namespace cairn::mapping
