#include "mapping/graph_slam.h"

#include <random>

#include "core/angles.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

// Options for a small synthetic world: Cartographer's defaults with smaller submaps and
// search windows, so that a 50 m loop closes in a test-sized run.
GraphSlamOptions testOptions(bool background) {
  GraphSlamOptions options;
  options.local_slam.submaps.num_range_data = 25;
  options.local_slam.real_time_correlative_scan_matcher.angular_search_window_deg = 10.0;
  options.pose_graph.run_in_background = background;
  options.pose_graph.optimize_every_n_nodes = 40;
  options.pose_graph.constraint_builder.sampling_ratio = 0.3;
  options.pose_graph.constraint_builder.max_constraint_distance_m = 5.0;
  options.pose_graph.constraint_builder.fast_correlative_scan_matcher.linear_search_window_m = 2.0;
  options.pose_graph.constraint_builder.fast_correlative_scan_matcher.angular_search_window_deg = 15.0;
  return options;
}

struct Run {
  std::vector<Pose2> truth;
  std::vector<Utime> stamps;
  std::vector<ScanResult> results;
  std::unique_ptr<GraphSlam> slam;
};

// Drives the loop with biased, noisy wheel odometry (2% scale, 0.5 degrees per step) and a
// 1 cm range noise lidar.
Run drive(const GraphSlamOptions& options, double step_m = 0.2) {
  Run run;
  run.truth = testing::loopTrajectory(step_m, 4.0);
  run.slam = std::make_unique<GraphSlam>(options);
  const testing::World world = testing::makeLoopWorld();
  testing::LidarModel lidar;
  lidar.num_beams = 180;
  lidar.max_range_m = 12.0;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.01);
  Pose2 T_odom_base;
  for (size_t k = 0; k < run.truth.size(); ++k) {
    const Utime utime = 1'000'000 + static_cast<Utime>(k) * 100'000;
    if (k > 0) {
      const Pose2 delta = run.truth[k - 1].between(run.truth[k]);
      T_odom_base = T_odom_base * Pose2(1.02 * delta.x(), delta.y(), delta.yaw() + degToRad(0.5));
    }
    run.slam->addOdometry(utime, T_odom_base);
    RangeData scan = testing::simulateScan(world, run.truth[k], lidar);
    for (auto& p : scan.returns) p *= static_cast<float>(1.0 + noise(rng) / std::max(0.1f, p.norm()));
    run.results.push_back(run.slam->addScan(utime, scan));
    run.stamps.push_back(utime);
  }
  run.slam->finish();
  return run;
}

double maxTranslationError(const Run& run) {
  double worst = 0.0;
  for (size_t k = 0; k < run.truth.size(); ++k) {
    const Pose2 estimate = *run.slam->poseAt(run.stamps[k]);
    const Pose2 T_world_map = run.truth[0];  // the map frame is the first base pose
    worst = std::max(worst, ((T_world_map * estimate).translation() - run.truth[k].translation()).norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("graph SLAM closes a loop in a synthetic world and keeps the error small") {
  const Run run = drive(testOptions(true));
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
  const Run background = drive(testOptions(true), 0.3);
  const Run inline_run = drive(testOptions(false), 0.3);
  CHECK(background.slam->status().num_loop_closures > 0);
  const auto a = background.slam->trajectory();
  const auto b = inline_run.slam->trajectory();
  REQUIRE(a.size() == b.size());
  for (size_t n = 0; n < a.size(); ++n) CHECK(a[n].T_map_base.isApprox(b[n].T_map_base, 1e-9));
}

TEST_CASE("graph SLAM reports scans it cannot use") {
  GraphSlam slam(testOptions(false));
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

}  // namespace cairn::mapping
