#include "mapping/real_time_correlative_scan_matcher.h"

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("real-time correlative matcher recovers a known offset in a room") {
  const testing::World room = testing::makeRoom();
  const testing::LidarModel lidar;
  const ProbabilityGrid grid = testing::mapFromPoses(room, {Pose2(0, 0, 0), Pose2(-1.0, -1.0, 0.5)}, lidar);
  const Pose2 truth(0.4, -0.3, 0.2);
  const PointCloud points = simulateScan(room, truth, lidar).returns;
  const Pose2 guess = truth * Pose2(0.07, -0.05, degToRad(6.0));
  RealTimeCorrelativeScanMatcherOptions options;
  options.linear_search_window_m = 0.15;
  const ScanMatchResult result = RealTimeCorrelativeScanMatcher(options).match(guess, points, grid);
  REQUIRE(result.found);
  CHECK(result.score > 0.5);
  CHECK((result.T_grid_node.translation() - truth.translation()).norm() < 0.05);
  CHECK(std::abs(angleDiff(result.T_grid_node.yaw(), truth.yaw())) < degToRad(1.0));
}

}  // namespace cairn::mapping
