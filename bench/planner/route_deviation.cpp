#include "route_deviation.h"

#include <algorithm>
#include <optional>

#include "planning/navigator.h"
#include "planning/scan_points.h"
#include "sim/simulator.h"

namespace cairn::bench {
namespace {

// Keeps the latest of each sensor output the planner uses, and judges the truth.
struct Sink : sim::SensorSink {
  std::optional<LaserScan> scan;
  std::optional<Pose2> T_odom_base;
  const planning::Navigator* navigator = nullptr;
  double max_deviation = 0.0, sum_deviation = 0.0;
  long samples = 0;
  void onScan(const LaserScan& s) override { scan = s; }
  void onOdometry(const sim::WheelOdometrySample& o) override { T_odom_base = o.T_odom_base; }
  void onGroundTruth(const sim::GroundTruth& truth) override {
    if (navigator->path().empty() || !navigator->status().active) return;
    const double d = planning::distanceToPath(navigator->path(), truth.T_world_base.translation());
    max_deviation = std::max(max_deviation, d);
    sum_deviation += d;
    ++samples;
  }
  void onTicks(const sim::WheelTicks&) override {}
  void onImu(const sim::ImuSample&) override {}
  void onGps(const sim::GpsFix&) override {}
};

}  // namespace

nlohmann::json routeDeviation(const sim::SimOptions& sim_options, std::shared_ptr<const sim::World> world,
                              const planning::OccupancyGrid& grid, planning::NavigatorOptions options, double speed_mps) {
  sim::SimOptions drive = sim_options;
  drive.route.waypoints_xy_m.clear();  // the navigator commands the robot
  const std::vector<std::vector<double>>& route = sim_options.route.waypoints_xy_m;
  const Pose2 T_world_odom = drive.initial_pose_xyyaw.pose();
  options.local_planner.limits.max_speed_mps = speed_mps;
  planning::Navigator navigator(options);
  navigator.setMap(grid);
  const Pose2 T_laser = drive.lidar.mount_xyyaw.pose();
  const Utime start = 1'000'000'000'000'000;
  sim::Simulator simulator(drive, world, start);
  Sink sink;
  sink.navigator = &navigator;
  // The route starts where the robot stands; a closed one ends there too.
  std::vector<Eigen::Vector2d> goals;
  for (size_t i = 1; i < route.size(); ++i) goals.emplace_back(route[i][0], route[i][1]);
  if (sim_options.route.closed) goals.emplace_back(route[0][0], route[0][1]);
  size_t reached = 0;
  const Utime dt = 50'000;
  Utime t = start;
  const Utime limit = start + secondsToUtime(4000.0 / speed_mps);
  navigator.setGoal(goals[0], 0.15);
  while (t < limit) {
    t += dt;
    simulator.advanceTo(t, sink);
    const double t_s = utimeToSeconds(t - start);
    if (sink.T_odom_base) navigator.setPose(T_world_odom * *sink.T_odom_base, t_s);
    if (sink.scan) navigator.setScan(planning::scanPoints(*sink.scan, T_laser, options.costmap.scan_obstacle_range_m), t_s);
    const planning::Twist cmd = navigator.step(t_s);
    simulator.command(t, cmd.vx_mps, cmd.yaw_rate_radps);
    if (navigator.status().active) continue;
    if (navigator.status().state != "reached" || ++reached == goals.size()) break;
    navigator.setGoal(goals[reached], 0.15);
  }
  return {{"speed_mps", speed_mps},
          {"max_deviation_m", sink.max_deviation},
          {"mean_deviation_m", sink.samples ? sink.sum_deviation / static_cast<double>(sink.samples) : 0.0},
          {"goals_reached", reached},
          {"goals", goals.size()},
          {"last_state", navigator.status().state},
          {"sim_time_s", utimeToSeconds(t - start)},
          {"collisions", simulator.collisions()}};
}

}  // namespace cairn::bench
