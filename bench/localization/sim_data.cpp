#include "sim_data.h"

#include "core/options.h"
#include "sim/simulator.h"
#include "world_map.h"

namespace cairn::bench {
namespace {

// Keeps the newest odometry and truth, and pairs them with each scan.
class Collector : public sim::SensorSink {
 public:
  explicit Collector(SimRun* run) : run_(run) {}
  void onScan(const LaserScan& scan) override { run_->frames.push_back({scan, odom_, truth_}); }
  void onTicks(const sim::WheelTicks&) override {}
  void onOdometry(const sim::WheelOdometrySample& odometry) override { odom_ = odometry.T_odom_base; }
  void onImu(const sim::ImuSample&) override {}
  void onGps(const sim::GpsFix&) override {}
  void onGroundTruth(const sim::GroundTruth& truth) override { truth_ = truth.T_world_base; }

 private:
  SimRun* run_;
  Pose2 odom_;
  Pose2 truth_;
};

}  // namespace

SimRun simulate(const std::string& sim_config, double duration_s, double map_resolution_m) {
  auto options = options::loadFile<sim::SimOptions>(sim_config);
  // The benchmark's truth must be fresh at each scan: sample it at the physics rate.
  options.ground_truth_rate_hz = options.physics_rate_hz;
  const auto world = sim::loadWorld(options.world);
  SimRun run;
  const auto& start = options.initial_pose_xyyaw;
  run.map = localizer::worldMap(*world, Eigen::Vector2d(start.x, start.y), map_resolution_m);
  run.T_base_laser = options.lidar.mount_xyyaw.pose();
  const Utime t0 = 1'700'000'000'000'000;
  sim::Simulator simulator(options, world, t0);
  Collector collector(&run);
  simulator.advanceTo(t0 + secondsToUtime(duration_s), collector);
  return run;
}

double distanceDriven(const SimRun& run, size_t from, size_t to) {
  double d = 0.0;
  for (size_t i = from + 1; i <= to && i < run.frames.size(); ++i) {
    d += (run.frames[i].T_world_base.translation() - run.frames[i - 1].T_world_base.translation()).norm();
  }
  return d;
}

}  // namespace cairn::bench
