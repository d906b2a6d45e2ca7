#include "mapping/pose_graph.h"

#include <map>

#include "core/angles.h"
#include "mapping/graph_slam.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

struct Run {
  std::vector<ScanResult> results;
  std::vector<int> nodes_before;  // nodes inserted before each scan
  std::vector<int> optimizations_seen;  // status().num_optimizations after each scan
  std::vector<TrajectoryPoint> trajectory;
};

// The loop world with 2% odometry scale error; the back end inline, lagged or in the background.
Run drive(bool run_in_background, int lag_nodes) {
  GraphSlamOptions options = testing::loopWorldSlamOptions(run_in_background);
  options.pose_graph.deterministic_lag_nodes = lag_nodes;
  GraphSlam slam(options);
  const std::vector<Pose2> truth = testing::loopTrajectory(0.3, 4.0);
  const testing::World world = testing::makeLoopWorld();
  testing::LidarModel lidar;
  lidar.num_beams = 180;
  lidar.max_range_m = 12.0;
  Run run;
  Pose2 T_odom_base;
  for (size_t k = 0; k < truth.size(); ++k) {
    const Utime utime = 1'000'000 + static_cast<Utime>(k) * 100'000;
    if (k > 0) {
      const Pose2 delta = truth[k - 1].between(truth[k]);
      T_odom_base = T_odom_base * Pose2(1.02 * delta.x(), delta.y(), delta.yaw() + degToRad(0.5));
    }
    slam.addOdometry(utime, T_odom_base);
    run.nodes_before.push_back(slam.status().num_nodes);
    run.results.push_back(slam.addScan(utime, testing::simulateScan(world, truth[k], lidar)));
    run.optimizations_seen.push_back(slam.status().num_optimizations);
  }
  slam.finish();
  run.trajectory = slam.trajectory();
  return run;
}

}  // namespace

TEST_CASE("lagged back end: inline results, exactly lag nodes late") {
  const int lag = 15;
  const Run inline_run = drive(false, 0);
  const Run lagged = drive(false, lag);
  REQUIRE(inline_run.results.size() == lagged.results.size());
  // The correction inline showed with n nodes inserted.
  std::map<int, Pose2> correction;
  for (size_t k = 0; k < inline_run.results.size(); ++k) {
    const ScanResult& r = inline_run.results[k];
    correction.emplace(inline_run.nodes_before[k], r.T_map_base * r.T_local_base.inverse());
  }
  int num_differing = 0;
  for (size_t k = 0; k < lagged.results.size(); ++k) {
    const ScanResult& r = lagged.results[k];
    // Local SLAM does not depend on the back end.
    REQUIRE(r.T_local_base.isApprox(inline_run.results[k].T_local_base, 1e-12));
    const int seen = std::max(0, lagged.nodes_before[k] - lag);
    REQUIRE(correction.count(seen) == 1);
    CHECK((r.T_map_base * r.T_local_base.inverse()).isApprox(correction.at(seen), 1e-12));
    num_differing += r.T_map_base.isApprox(inline_run.results[k].T_map_base, 1e-9) ? 0 : 1;
  }
  CHECK(num_differing > 0);  // the lag shows
  CHECK(inline_run.optimizations_seen.back() >= 2);
  // The final optimisation waits for everything: the same trajectory as inline and in the background.
  const Run background = drive(true, lag);
  for (const Run* other : {&lagged, &background}) {
    REQUIRE(other->trajectory.size() == inline_run.trajectory.size());
    for (size_t n = 0; n < inline_run.trajectory.size(); ++n) {
      CHECK(other->trajectory[n].T_map_base.isApprox(inline_run.trajectory[n].T_map_base, 1e-12));
    }
  }
}

}  // namespace cairn::mapping
