#include "mapping/ceres_scan_matcher.h"

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("Ceres scan matcher recovers a small offset in a room") {
  const testing::World room = testing::makeRoom();
  const testing::LidarModel lidar;
  const ProbabilityGrid grid = testing::mapFromPoses(room, {Pose2(0, 0, 0), Pose2(1.0, -1.0, -0.3)}, lidar);
  const Pose2 truth(0.3, 0.2, 0.1);
  const PointCloud points = simulateScan(room, truth, lidar).returns;
  const Pose2 guess = truth * Pose2(0.04, -0.03, degToRad(1.5));
  CeresScanMatcherOptions options;
  options.translation_weight = 0.0;  // no prior: the map alone must pull the scan in
  options.rotation_weight = 0.0;
  const CeresScanMatchResult result = CeresScanMatcher(options).match(guess.translation(), guess, points, grid);
  CHECK(result.final_cost < result.initial_cost);
  CHECK((result.T_grid_node.translation() - truth.translation()).norm() < 0.02);  // under half a cell, from 5 cm off
  CHECK(std::abs(angleDiff(result.T_grid_node.yaw(), truth.yaw())) < degToRad(0.3));
}

TEST_CASE("Ceres scan matcher's prior holds the pose where the map says nothing") {
  const ProbabilityGrid empty(ProbabilityGridOptions{}, Eigen::Vector2f::Zero());
  const PointCloud points = {{1.f, 0.f}, {0.f, 1.f}};
  const Pose2 guess(0.5, 0.5, 0.3);
  const CeresScanMatchResult result =
      CeresScanMatcher(CeresScanMatcherOptions{}).match(Eigen::Vector2d(0.5, 0.4), guess, points, empty);
  CHECK(result.T_grid_node.isApprox(Pose2(0.5, 0.4, 0.3), 1e-4));
}

}  // namespace cairn::mapping
