#include "mapping/scan_to_scan_matcher.h"

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

// A long corridor along x with no feature in its first 40 m: the walls fix y and the
// yaw, nothing fixes x.
testing::World makeCorridor() {
  testing::World world;
  world.segments.push_back({{-40.0, -1.0}, {40.0, -1.0}});
  world.segments.push_back({{-40.0, 1.0}, {40.0, 1.0}});
  return world;
}

}  // namespace

TEST_CASE("scan-to-scan matcher recovers the relative pose of two scans in a room") {
  const testing::World room = testing::makeRoom();
  const testing::LidarModel lidar;
  const Pose2 T_world_reference(0.3, 0.2, 0.1);
  const Pose2 T_world_scan = T_world_reference * Pose2(0.25, 0.05, degToRad(4.0));
  const PointCloud reference = testing::simulateScan(room, T_world_reference, lidar).returns;
  const PointCloud scan = testing::simulateScan(room, T_world_scan, lidar).returns;
  const Pose2 truth = T_world_reference.between(T_world_scan);
  ScanToScanMatcherOptions options;
  options.translation_prior_weight = 0.0;  // the room fixes every direction
  const Pose2 start = truth * Pose2(0.05, -0.04, degToRad(1.5));
  const auto match = ScanToScanMatcher(options).match(reference, scan, start);
  REQUIRE(match.has_value());
  CHECK((match->T_reference_scan.translation() - truth.translation()).norm() < 0.005);
  CHECK(std::abs(angleDiff(match->T_reference_scan.yaw(), truth.yaw())) < degToRad(0.05));
  CHECK(match->matched > static_cast<int>(scan.size() / 2));
}

TEST_CASE("scan-to-scan matcher keeps the starting step along a corridor and fixes the rest") {
  const testing::World corridor = makeCorridor();
  const testing::LidarModel lidar;
  const Pose2 T_world_reference(0.0, 0.1, 0.0);
  const Pose2 T_world_scan(0.3, 0.0, degToRad(2.0));
  const PointCloud reference = testing::simulateScan(corridor, T_world_reference, lidar).returns;
  const PointCloud scan = testing::simulateScan(corridor, T_world_scan, lidar).returns;
  const Pose2 truth = T_world_reference.between(T_world_scan);
  // 6 cm short along the corridor, 3 cm off across it and 1 degree off.
  const Pose2 start(truth.x() - 0.06, truth.y() + 0.03, truth.yaw() + degToRad(1.0));
  const auto match = ScanToScanMatcher(ScanToScanMatcherOptions{}).match(reference, scan, start);
  REQUIRE(match.has_value());
  CHECK(std::abs(match->T_reference_scan.x() - start.x()) < 0.01);  // the prior holds the step
  CHECK(std::abs(match->T_reference_scan.y() - truth.y()) < 0.005);
  CHECK(std::abs(angleDiff(match->T_reference_scan.yaw(), truth.yaw())) < degToRad(0.05));
}

TEST_CASE("scan-to-scan matcher refuses matches it cannot trust") {
  const testing::World room = testing::makeRoom();
  const testing::LidarModel lidar;
  const PointCloud reference = testing::simulateScan(room, Pose2(0.3, 0.2, 0.1), lidar).returns;
  const ScanToScanMatcher matcher{ScanToScanMatcherOptions{}};
  SECTION("too few points") { CHECK_FALSE(matcher.match(reference, {}, Pose2()).has_value()); }
  SECTION("a scan from elsewhere") {
    const PointCloud elsewhere = testing::simulateScan(room, Pose2(-3.0, 2.5, 2.0), lidar).returns;
    CHECK_FALSE(matcher.match(reference, elsewhere, Pose2()).has_value());
  }
  SECTION("a correction beyond the limits") {
    const PointCloud scan = testing::simulateScan(room, Pose2(0.3, 0.2, 0.1), lidar).returns;
    ScanToScanMatcherOptions options;
    options.max_correction_deg = 0.5;
    CHECK_FALSE(ScanToScanMatcher(options).match(reference, scan, Pose2(0.0, 0.0, degToRad(1.5))).has_value());
    CHECK(ScanToScanMatcher(ScanToScanMatcherOptions{}).match(reference, scan, Pose2(0.0, 0.0, degToRad(1.5))).has_value());
  }
}

}  // namespace cairn::mapping
