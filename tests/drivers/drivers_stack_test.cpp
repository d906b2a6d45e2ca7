// The stack maps the simulated world through the drivers: the emulator stands in for
// the RPLIDAR and the motor base (the simulator's route drives, as a remote control
// would), cairn-lidar-driver and cairn-base-driver publish LIDAR_SCAN and ODOM_WHEEL,
// and cairn-mapper (configs/mapper/sim.yaml) builds the map. Its trajectory must follow
// the simulator's ground truth.

#include <signal.h>

#include <cmath>
#include <cstdio>

#include "cairn/occupancy_grid_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "core/pose2.h"
#include "driver_rig.h"
#include "testing/catch.h"

namespace cairn {
namespace {

Pose2 poseOf(const pose2_stamped_t& m) { return Pose2(m.x_m, m.y_m, m.yaw_rad); }

const pose2_stamped_t* at(const std::vector<pose2_stamped_t>& poses, Utime utime) {
  const pose2_stamped_t* best = nullptr;
  for (const auto& p : poses) {
    if (!best || std::llabs(p.utime - utime) < std::llabs(best->utime - utime)) best = &p;
  }
  return best && std::llabs(best->utime - utime) < 30'000 ? best : nullptr;
}

}  // namespace

TEST_CASE("the mapper maps the simulated world through the lidar and base drivers") {
  testing::DriverRig rig("stack");
  std::vector<pose2_stamped_t> truth, map_poses;
  int maps = 0;
  slam_status_t slam{};
  rig.bus().subscribe<pose2_stamped_t>("GROUND_TRUTH", [&](const pose2_stamped_t& m) { truth.push_back(m); });
  rig.bus().subscribe<pose2_stamped_t>("POSE_MAP", [&](const pose2_stamped_t& m) { map_poses.push_back(m); });
  rig.bus().subscribe<occupancy_grid_t>("MAP", [&](const occupancy_grid_t&) { ++maps; });
  std::vector<pose2_stamped_t> odom;
  rig.bus().subscribe<wheel_odometry_t>("ODOM_WHEEL", [&](const wheel_odometry_t& m) {
    pose2_stamped_t p{};
    p.utime = m.utime;
    p.x_m = m.x_m;
    p.y_m = m.y_m;
    p.yaw_rad = m.yaw_rad;
    odom.push_back(p);
  });
  rig.bus().subscribe<slam_status_t>("SLAM_STATUS", [&](const slam_status_t& m) { slam = m; });
  rig.startEmulator("lidar,base", 0.0, 0.0, "base: {idle: route}\n");
  const std::string base_config = rig.writeConfig(
      "base.yaml", "extends: @SRC@/configs/drivers/base_emulated.yaml\ndriver:\n  serial: {device: " +
                       rig.devicePath("base") + "}\n");
  const std::string lidar_config = rig.writeConfig(
      "lidar.yaml", "extends: @SRC@/configs/drivers/lidar_emulated.yaml\ndriver:\n  serial: {device: " +
                        rig.devicePath("lidar") + "}\n");
  const std::string url = rig.bus().url();
  testing::ChildProcess base({testing::binDir() + "/cairn-base-driver", "--config", base_config, "--lcm-url", url},
                             rig.dir() + "/base.log");
  testing::ChildProcess lidar({testing::binDir() + "/cairn-lidar-driver", "--config", lidar_config, "--lcm-url", url},
                              rig.dir() + "/lidar.log");
  testing::ChildProcess mapper({testing::binDir() + "/cairn-mapper", "--config", "configs/mapper/sim.yaml",
                                "--lcm-url", url},
                               rig.dir() + "/mapper.log");
  // 20 s of the route: out along the corridor at 0.5 m/s.
  REQUIRE(rig.waitFor([&] { return map_poses.size() >= 150; }, 40.0));
  CHECK(maps >= 1);
  CHECK(slam.num_scans >= 100);
  // The mapper's motion between its first and last pose is the robot's true motion.
  const pose2_stamped_t* truth_first = at(truth, map_poses[5].utime);
  const pose2_stamped_t* truth_last = at(truth, map_poses.back().utime);
  REQUIRE(truth_first);
  REQUIRE(truth_last);
  const Pose2 true_motion = poseOf(*truth_first).inverse() * poseOf(*truth_last);
  const Pose2 mapped_motion = poseOf(map_poses[5]).inverse() * poseOf(map_poses.back());
  const double error_m = (true_motion.translation() - mapped_motion.translation()).norm();
  std::printf("stack through drivers: %zu poses, %d scans in the graph, true motion (%.2f, %.2f) m, mapped (%.2f, %.2f) m, "
              "error %.3f m, %.4f rad\n",
              map_poses.size(), slam.num_scans, true_motion.x(), true_motion.y(), mapped_motion.x(), mapped_motion.y(), error_m,
              std::abs(std::remainder(true_motion.yaw() - mapped_motion.yaw(), 2 * M_PI)));
  const pose2_stamped_t* odom_first = at(odom, map_poses[5].utime);
  const pose2_stamped_t* odom_last = at(odom, map_poses.back().utime);
  REQUIRE(odom_first);
  REQUIRE(odom_last);
  const Pose2 odom_motion = poseOf(*odom_first).inverse() * poseOf(*odom_last);
  std::printf("wheel odometry through the base driver: (%.2f, %.2f) m\n", odom_motion.x(), odom_motion.y());
  CHECK(true_motion.translation().norm() > 3.0);
  CHECK(error_m < 0.3);
  CHECK(std::abs(std::remainder(true_motion.yaw() - mapped_motion.yaw(), 2 * M_PI)) < 0.05);
  mapper.signal(SIGINT);
  CHECK(mapper.waitFor(std::chrono::seconds(10)).value_or(-1) == 0);
}

}  // namespace cairn
