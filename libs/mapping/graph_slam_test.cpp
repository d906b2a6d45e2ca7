#include "mapping/graph_slam.h"

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

// Input faults the mapper must report and ride through.
struct BadInput {
  bool invalid_scans = false;     // every beam of every 25th scan is NaN
  bool stamp_jumps = false;       // a 30 s gap in the stamps; every 40th scan also sent stamped in the past
  bool missing_odometry = false;  // no odometry for one second
};

struct Run {
  std::vector<Pose2> truth;
  std::vector<Utime> stamps;
  std::vector<ScanResult> results;
  std::unique_ptr<GraphSlam> slam;
  int num_sent_invalid = 0;
  int num_sent_out_of_order = 0;
  int num_reported_out_of_order = 0;
};

// Drives the loop with biased, noisy wheel odometry (2% scale, 0.5 degrees per step) and a
// 1 cm range noise lidar.
Run drive(const GraphSlamOptions& options, double step_m = 0.2, const BadInput& bad = {}) {
  Run run;
  const testing::LoopDrive loop(step_m, true);
  run.truth = loop.truth;
  run.slam = std::make_unique<GraphSlam>(options);
  for (size_t k = 0; k < run.truth.size(); ++k) {
    const Utime utime = testing::LoopDrive::stamp(k) + (bad.stamp_jumps && k >= 60 ? 30'000'000 : 0);
    if (!(bad.missing_odometry && k >= 100 && k < 110)) run.slam->addOdometry(utime, loop.odometry[k]);
    RangeData scan = loop.scans[k];
    if (bad.invalid_scans && k % 25 == 7) {
      for (auto& p : scan.returns) p = Eigen::Vector2f::Constant(std::nanf(""));
      ++run.num_sent_invalid;
    }
    if (bad.stamp_jumps && k % 40 == 13) {
      ++run.num_sent_out_of_order;
      const ScanStatus status = run.slam->addScan(utime - 500'000, scan).status;
      run.num_reported_out_of_order += status == ScanStatus::kOutOfOrder ? 1 : 0;
    }
    run.results.push_back(run.slam->addScan(utime, scan));
    run.stamps.push_back(utime);
  }
  run.slam->finish();
  return run;
}

double maxTranslationError(const Run& run) {
  double worst = 0.0;
  for (size_t k = 0; k < run.truth.size(); ++k) {
    if (run.results[k].status == ScanStatus::kNoValidPoints) continue;  // nothing to locate it by
    const Pose2 estimate = *run.slam->poseAt(run.stamps[k]);
    const Pose2 T_world_map = run.truth[0];  // the map frame is the first base pose
    worst = std::max(worst, ((T_world_map * estimate).translation() - run.truth[k].translation()).norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("graph SLAM closes a loop in a synthetic world and keeps the error small") {
  const Run run = drive(testing::loopWorldSlamOptions(true));
  const MapperStatus status = run.slam->status();
  CAPTURE(status.num_nodes, status.num_submaps, status.num_constraints, status.num_loop_closures,
          status.num_optimizations, status.last_optimization_s);
  CHECK(status.num_scans == static_cast<int>(run.truth.size()));
  CHECK(status.num_submaps >= 4);
  CHECK(status.num_loop_closures > 0);
  CHECK(status.num_optimizations >= 2);
  CHECK(maxTranslationError(run) < 0.1);
  const Pose2 final_error = run.truth[0].inverse() * run.truth.back();
  const Pose2 final_estimate = *run.slam->poseAt(run.stamps.back());
  CHECK(std::abs(angleDiff(final_estimate.yaw(), final_error.yaw())) < degToRad(1.0));
  const auto trajectory = run.slam->trajectory();
  CHECK(static_cast<int>(trajectory.size()) == status.num_nodes);
  CHECK(trajectory.front().utime == run.stamps.front());

  const OccupancyGrid map = run.slam->occupancyGrid();
  REQUIRE(map.width > 0);
  // The outer wall of the world, 16 m x 12 m, fits the map with a little margin.
  CHECK(map.width * map.resolution_m == Approx(16.0).margin(1.0));
  CHECK(map.height * map.resolution_m == Approx(12.0).margin(1.0));
}

TEST_CASE("graph SLAM gives the same result with the back end in the background or inline") {
  const Run background = drive(testing::loopWorldSlamOptions(true), 0.3);
  const Run inline_run = drive(testing::loopWorldSlamOptions(false), 0.3);
  CHECK(background.slam->status().num_loop_closures > 0);
  const auto a = background.slam->trajectory();
  const auto b = inline_run.slam->trajectory();
  REQUIRE(a.size() == b.size());
  for (size_t n = 0; n < a.size(); ++n) CHECK(a[n].T_map_base.isApprox(b[n].T_map_base, 1e-9));
}

TEST_CASE("graph SLAM reports scans it cannot use") {
  GraphSlam slam(testing::loopWorldSlamOptions(false));
  RangeData empty;
  CHECK(slam.addScan(1000, empty).status == ScanStatus::kNoValidPoints);
  RangeData one;
  one.returns = {{1.f, 0.f}, {0.f, 1.f}, {-1.f, 0.f}};
  CHECK(slam.addScan(2000, one).status == ScanStatus::kInserted);
  CHECK(slam.addScan(2000, one).status == ScanStatus::kOutOfOrder);
  CHECK(slam.addScan(3000, one).status == ScanStatus::kMotionFiltered);
  one.returns.push_back({std::nanf(""), 1.f});
  CHECK(slam.addScan(4000, one).status == ScanStatus::kMotionFiltered);
  const MapperStatus status = slam.status();
  CHECK(status.num_dropped_scans == 1);
  CHECK(status.num_nodes == 1);
  REQUIRE(slam.poseAt(3000));
  CHECK(slam.poseAt(3000)->isApprox(Pose2(), 0.05));  // three points match to within a cell
}


TEST_CASE("graph SLAM reports bad input and keeps mapping through it") {
  BadInput bad;
  SECTION("scans with every beam invalid") { bad.invalid_scans = true; }
  SECTION("stamps that jump forward and back") { bad.stamp_jumps = true; }
  SECTION("a second without odometry") { bad.missing_odometry = true; }
  const Run run = drive(testing::loopWorldSlamOptions(false), 0.2, bad);
  int num_invalid = 0;
  for (const auto& result : run.results) num_invalid += result.status == ScanStatus::kNoValidPoints ? 1 : 0;
  CHECK(num_invalid == run.num_sent_invalid);
  CHECK(run.num_reported_out_of_order == run.num_sent_out_of_order);
  CHECK(run.slam->status().num_dropped_scans == run.num_sent_out_of_order);
  CHECK(run.slam->status().num_scans == static_cast<int>(run.truth.size()));
  CHECK(run.slam->status().num_loop_closures > 0);
  // Ten scans without odometry, from its last sample on (half a second of extrapolation).
  CHECK(run.slam->status().num_scans_without_odometry == (bad.missing_odometry ? 5 : 0));
  // Without odometry the prediction is the last scans' velocity, a little worse than wheels;
  // counting the gap's motion twice when odometry returns would be off by about a metre.
  CHECK(maxTranslationError(run) < (bad.missing_odometry ? 0.25 : 0.1));
}

}  // namespace cairn::mapping
