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

namespace cairn::particle_slam {
namespace {

// The robot drives 4 m along the loop world's first corridor, backs up 2 m and drives on;
// the odometry reports the back-up as forward motion (speed without its sign, as Freiburg
// 079's); the turn-around changes the velocity by 1 m/s within one 0.2 s scan period
// (5 m/s^2). Returns the largest position error of the mapper against the truth.
double reversedOdometryError(bool handle_reversal, int* num_reversed, double max_acceleration_mps2 = 0.0) {
  const mapping::testing::World world = mapping::testing::makeLoopWorld();
  const mapping::testing::LidarModel lidar{180, 20.0};
  const std::vector<Pose2> loop = mapping::testing::loopTrajectory(0.1, 0.0);
  std::vector<Pose2> truth(loop.begin(), loop.begin() + 41);
  for (int i = 39; i >= 20; --i) truth.push_back(loop[static_cast<size_t>(i)]);
  for (int i = 21; i <= 60; ++i) truth.push_back(loop[static_cast<size_t>(i)]);
  RbpfOptions options;
  options.filter.num_particles = 5;
  options.extra_predictions.reversed_odometry.enabled = handle_reversal;
  options.extra_predictions.max_acceleration_mps2 = max_acceleration_mps2;
  RbpfMapper mapper(options);
  Pose2 odometry = truth.front();
  for (size_t i = 0; i < truth.size(); ++i) {
    const Utime utime = 1'000'000 + static_cast<Utime>(i) * 200'000;
    if (i > 0) {
      const Pose2 step = truth[i - 1].between(truth[i]);
      odometry = odometry * Pose2(std::abs(step.x()), step.y(), step.yaw());
    }
    mapper.addOdometry(utime, odometry);
    mapper.addScan(utime, mapping::testing::simulateScan(world, truth[i], lidar));
  }
  double max_error_m = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const auto pose = mapper.poseAt(1'000'000 + static_cast<Utime>(i) * 200'000);
    REQUIRE(pose);
    max_error_m = std::max(max_error_m, (pose->translation() - truth.front().between(truth[i]).translation()).norm());
  }
  *num_reversed = mapper.rbpfStatus().num_reversed_odometry;
  return max_error_m;
}

}  // namespace

TEST_CASE("rbpf mapper: odometry that reports a back-up as forward motion is taken reversed when the map says so") {
  int reversed_off = 0, reversed_on = 0;
  const double error_off = reversedOdometryError(false, &reversed_off);
  const double error_on = reversedOdometryError(true, &reversed_on);
  INFO("max error without reversal " << error_off << " m, with " << error_on << " m (" << reversed_on
                                     << " scans reversed)");
  CHECK(reversed_off == 0);
  CHECK(error_off > 0.5);
  CHECK(reversed_on >= 15);  // the 20 back-up scans, less those matched the same either way
  CHECK(reversed_on <= 25);
  CHECK(error_on < 0.1);
}

TEST_CASE("rbpf mapper: a reversal that needs more than max_acceleration_mps2 is not tried") {
  int reversed_fast = 0, reversed_slow = 0;
  const double error_fast = reversedOdometryError(true, &reversed_fast, 8.0);  // 5 m/s^2 needed: allowed
  const double error_slow = reversedOdometryError(true, &reversed_slow, 2.0);  // not allowed
  INFO("max error at 8 m/s^2 " << error_fast << " m (" << reversed_fast << " reversed), at 2 m/s^2 " << error_slow
                               << " m (" << reversed_slow << ")");
  CHECK(reversed_fast >= 15);
  CHECK(error_fast < 0.1);
  CHECK(reversed_slow == 0);
  CHECK(error_slow > 0.5);
}

TEST_CASE("rbpf mapper: scans before the first odometry message count as standing still") {
  const mapping::testing::World world = mapping::testing::makeLoopWorld();
  const mapping::testing::LidarModel lidar{180, 20.0};
  const std::vector<Pose2> loop = mapping::testing::loopTrajectory(0.1, 0.0);
  RbpfOptions options;
  options.filter.num_particles = 3;
  RbpfMapper mapper(options);
  // The odometry frame's origin is far from the robot: a mapper that took the first
  // odometry pose as motion from the origin would jump by 20 m.
  const Pose2 T_odom_start(12.0, -16.0, 2.0);
  mapper.addScan(1'000'000, mapping::testing::simulateScan(world, loop[0], lidar));
  for (int i = 1; i <= 10; ++i) {
    const Utime utime = 1'000'000 + i * 200'000;
    mapper.addOdometry(utime, T_odom_start * loop[0].between(loop[static_cast<size_t>(i)]));
    mapper.addScan(utime, mapping::testing::simulateScan(world, loop[static_cast<size_t>(i)], lidar));
  }
  const auto pose = mapper.poseAt(1'000'000 + 10 * 200'000);
  REQUIRE(pose);
  CHECK((pose->translation() - loop[0].between(loop[10]).translation()).norm() < 0.1);
}

}  // namespace cairn::particle_slam

namespace cairn::particle_slam {
namespace {

// Mean position error of every scan (steps and the scans between them) driving 6 m along
// the loop world's first corridor with odometry 5 % long and drifting in yaw.
double betweenStepError(double refine_sigma) {
  const mapping::testing::World world = mapping::testing::makeLoopWorld();
  const mapping::testing::LidarModel lidar{180, 20.0};
  const std::vector<Pose2> loop = mapping::testing::loopTrajectory(0.1, 0.0);
  RbpfOptions options;
  options.filter.num_particles = 5;
  options.update.refine_sigma = refine_sigma;
  RbpfMapper mapper(options);
  Pose2 odometry = loop.front();
  double sum_m = 0.0;
  const int n = 61;
  for (int i = 0; i < n; ++i) {
    const Utime utime = 1'000'000 + static_cast<Utime>(i) * 200'000;
    if (i > 0) {
      const Pose2 step = loop[static_cast<size_t>(i - 1)].between(loop[static_cast<size_t>(i)]);
      odometry = odometry * Pose2(1.05 * step.x(), step.y(), step.yaw() + 0.002);
    }
    mapper.addOdometry(utime, odometry);
    mapper.addScan(utime, mapping::testing::simulateScan(world, loop[static_cast<size_t>(i)], lidar));
  }
  for (int i = 0; i < n; ++i) {
    const auto pose = mapper.poseAt(1'000'000 + static_cast<Utime>(i) * 200'000);
    REQUIRE(pose);
    sum_m += (pose->translation() - loop.front().between(loop[static_cast<size_t>(i)]).translation()).norm();
  }
  return sum_m / n;
}

}  // namespace

TEST_CASE("rbpf mapper: refining the between-step match with a sharper score places the scans nearer the truth") {
  const double flat = betweenStepError(0.0);
  const double refined = betweenStepError(0.01);
  INFO("mean error with GMapping's flat score " << flat << " m, refined " << refined << " m");
  // Measured 0.030 and 0.022 m: the step poses (the proposal's draws) keep a few cm.
  CHECK(refined < 0.85 * flat);
  CHECK(refined < 0.025);
}

}  // namespace cairn::particle_slam
