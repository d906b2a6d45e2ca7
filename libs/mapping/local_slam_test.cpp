#include "mapping/local_slam.h"

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("local SLAM turns far returns into misses and cuts misses") {
  LocalSlamOptions options;
  options.min_range_m = 0.2;
  options.max_range_m = 10.0;
  options.missing_data_ray_length_m = 5.0;
  LocalSlam slam(options);
  RangeData scan;
  scan.origin = {0.1f, 0.f};
  scan.returns = {{2.1f, 0.f}, {0.15f, 0.f}, {20.1f, 0.f}, {std::nanf(""), 0.f}};
  scan.misses = {{0.1f, 30.f}};
  const RangeData filtered = slam.filterRanges(scan);
  REQUIRE(filtered.returns.size() == 1);
  CHECK(filtered.returns[0].isApprox(Eigen::Vector2f(2.1f, 0.f)));
  REQUIRE(filtered.misses.size() == 2);
  CHECK(filtered.misses[0].isApprox(Eigen::Vector2f(5.1f, 0.f)));
  CHECK(filtered.misses[1].isApprox(Eigen::Vector2f(0.1f, 5.f)));
}

namespace {

LocalSlamResult matchAfterFiveViews(const LocalSlamOptions& options, const Pose2& truth, const Pose2& predicted,
                                    const std::vector<AlternativePrediction>& alternatives = {}) {
  const testing::World room = testing::makeRoom();
  const testing::LidarModel lidar;
  LocalSlam slam(options);
  const Pose2 start(0.0, 0.0, 0.0);
  // The same view five times (the motion filter passes them on time), for a confident submap.
  for (int k = 0; k < 5; ++k) slam.addScan(k * 6'000'000, testing::simulateScan(room, start, lidar), start);
  return slam.addScan(30'000'000, testing::simulateScan(room, truth, lidar), predicted, alternatives);
}

}  // namespace

TEST_CASE("local SLAM corrects a wrong prediction by scan matching") {
  const Pose2 truth(0.3, 0.1, degToRad(5.0));
  const Pose2 predicted(0.35, 0.05, degToRad(8.0));  // 7 cm and 3 degrees off
  const LocalSlamResult result = matchAfterFiveViews(LocalSlamOptions{}, truth, predicted);
  CHECK(result.matched);
  // The translation prior (weight 2) pulls toward the prediction; rotation is free.
  CHECK((result.T_local_base.translation() - truth.translation()).norm() < 0.05);
  CHECK(std::abs(angleDiff(result.T_local_base.yaw(), truth.yaw())) < degToRad(0.5));
  REQUIRE(result.insertion);
  CHECK(result.insertion->submaps.size() == 1);
  CHECK(result.insertion->submaps[0]->numRangeData() == 6);
  CHECK_FALSE(result.insertion->finished[0]);
  CHECK(result.insertion->points_node.size() >= 100);
}

TEST_CASE("local SLAM with a weak translation prior matches to within a fraction of a cell") {
  LocalSlamOptions options;
  options.ceres_scan_matcher.translation_weight = 0.1;
  const Pose2 truth(0.3, 0.1, degToRad(5.0));
  const LocalSlamResult result = matchAfterFiveViews(options, truth, Pose2(0.35, 0.05, degToRad(8.0)));
  CHECK((result.T_local_base.translation() - truth.translation()).norm() < 0.015);
  CHECK(std::abs(angleDiff(result.T_local_base.yaw(), truth.yaw())) < degToRad(0.3));
}

TEST_CASE("local SLAM gives each node its pose relative to the node before from their scans") {
  const Pose2 truth(0.3, 0.1, degToRad(5.0));
  const Pose2 predicted(0.35, 0.05, degToRad(8.0));
  const LocalSlamResult result = matchAfterFiveViews(LocalSlamOptions{}, truth, predicted);
  REQUIRE(result.insertion);
  REQUIRE(result.insertion->T_previous_node);  // the node before is at the origin
  const Pose2& scans = *result.insertion->T_previous_node;
  CHECK((scans.translation() - truth.translation()).norm() < 0.01);
  CHECK(std::abs(angleDiff(scans.yaw(), truth.yaw())) < degToRad(0.05));
  CHECK_FALSE(result.scan_to_scan_rejected);

  LocalSlamOptions off;
  off.scan_to_scan_matcher.enabled = false;
  const LocalSlamResult without = matchAfterFiveViews(off, truth, predicted);
  REQUIRE(without.insertion);
  CHECK_FALSE(without.insertion->T_previous_node);
}

TEST_CASE("local SLAM takes an extra guess only where the scan tells it from poses along the step") {
  const Pose2 truth(0.3, 0.1, degToRad(5.0));
  const Pose2 predicted(-0.15, 0.1, degToRad(5.0));  // 0.45 m off: outside the correlative window
  const std::vector<AlternativePrediction> guesses = {{Pose2(0.32, 0.1, degToRad(5.0)), 0.02}};
  SECTION("in a room the guess is distinct and wins") {
    const LocalSlamResult result = matchAfterFiveViews(LocalSlamOptions{}, truth, predicted, guesses);
    CHECK(result.extra_prediction_taken);
    CHECK(result.extra_predictions_indistinct == 0);
    CHECK((result.T_local_base.translation() - truth.translation()).norm() < 0.03);
  }
  SECTION("a guess that must stand out more than any scan can is counted and not taken") {
    LocalSlamOptions options;
    options.extra_predictions.min_distinctness = 1.0;
    const LocalSlamResult result = matchAfterFiveViews(options, truth, predicted, guesses);
    CHECK_FALSE(result.extra_prediction_taken);
    CHECK(result.extra_predictions_indistinct == 1);
    // Matched around the prediction instead: the window cannot reach the truth.
    CHECK((result.T_local_base.translation() - truth.translation()).norm() > 0.2);
  }
}

}  // namespace cairn::mapping
