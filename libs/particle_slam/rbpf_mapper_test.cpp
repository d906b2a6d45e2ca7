#include "particle_slam/rbpf_mapper.h"

#include <cmath>

#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::particle_slam {

namespace mt = mapping::testing;

TEST_CASE("rbpf mapper around a loop: gated steps, best trajectory closer to the truth than drifting odometry") {
  const mt::World world = mt::makeLoopWorld();
  const mt::LidarModel lidar{180, 20.0};
  const std::vector<Pose2> truth = mt::loopTrajectory(0.2, 2.0);
  RbpfOptions options;
  options.filter.num_particles = 5;
  options.update.linear_update_m = 1.0;
  options.update.angular_update_rad = 0.3;
  RbpfMapper mapper(options);
  // Odometry that over-reads distance by 3% and turns 0.5 degree per metre to the left.
  Pose2 odometry = truth.front();
  double odometry_error_m = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const Utime utime = 1'000'000 + static_cast<Utime>(i) * 200'000;
    if (i > 0) {
      const Pose2 step = truth[i - 1].between(truth[i]);
      const double d = std::hypot(step.x(), step.y());
      odometry = odometry * Pose2(1.03 * step.x(), 1.03 * step.y(), step.yaw() + 0.0087 * d);
    }
    odometry_error_m = std::max(odometry_error_m, (odometry.translation() - truth[i].translation()).norm());
    mapper.addOdometry(utime, odometry);
    const mapping::ScanResult result = mapper.addScan(utime, mt::simulateScan(world, truth[i], lidar));
    CHECK(result.status != mapping::ScanStatus::kOutOfOrder);
  }
  const mapping::MapperStatus status = mapper.status();
  CHECK(status.num_scans == static_cast<int>(truth.size()));
  CHECK(status.num_nodes > 20);
  CHECK(status.num_nodes < static_cast<int>(truth.size()) / 3);
  double max_error_m = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const auto pose = mapper.poseAt(1'000'000 + static_cast<Utime>(i) * 200'000);
    REQUIRE(pose);
    // The first pose is the map origin; truth starts at truth.front().
    const Pose2 expected = truth.front().between(truth[i]);
    max_error_m = std::max(max_error_m, (pose->translation() - expected.translation()).norm());
  }
  INFO("odometry max error " << odometry_error_m << " m, rbpf max error " << max_error_m << " m");
  CHECK(odometry_error_m > 1.0);
  CHECK(max_error_m < 0.15);
  CHECK(mapper.trajectory().size() == static_cast<size_t>(status.num_nodes));
  const RbpfStatus rbpf = mapper.rbpfStatus();
  CHECK(rbpf.num_particles == 5);
  CHECK(rbpf.effective_sample_size > 0.0);
  CHECK(rbpf.num_matched > 0);
  const mapping::OccupancyGrid grid = mapper.occupancyGrid();
  CHECK(grid.width > 300);  // the 16 m world at 0.05 m
  // A scan stamped before the last one is dropped and counted.
  CHECK(mapper.addScan(1'000'000, mt::simulateScan(world, truth[0], lidar)).status == mapping::ScanStatus::kOutOfOrder);
  CHECK(mapper.status().num_dropped_scans == 1);
}

}  // namespace cairn::particle_slam
