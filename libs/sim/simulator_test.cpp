#include "sim/simulator.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::sim {
namespace {

// Records everything the simulator produces.
struct Recorder : SensorSink {
  std::vector<LaserScan> scans;
  std::vector<WheelTicks> ticks;
  std::vector<WheelOdometrySample> odometry;
  std::vector<ImuSample> imu;
  std::vector<GpsFix> gps;
  std::vector<GroundTruth> truth;
  void onScan(const LaserScan& s) override { scans.push_back(s); }
  void onTicks(const WheelTicks& t) override { ticks.push_back(t); }
  void onOdometry(const WheelOdometrySample& o) override { odometry.push_back(o); }
  void onImu(const ImuSample& i) override { imu.push_back(i); }
  void onGps(const GpsFix& g) override { gps.push_back(g); }
  void onGroundTruth(const GroundTruth& g) override { truth.push_back(g); }
  void onSonar(const SonarReading& s) override { sonar.push_back(s); }
  std::vector<SonarReading> sonar;

  // Ground truth at t, interpolated between the samples around it.
  Pose2 truthAt(Utime t) const {
    for (size_t i = 1; i < truth.size(); ++i) {
      if (truth[i].utime >= t) {
        const double s = static_cast<double>(t - truth[i - 1].utime) / static_cast<double>(truth[i].utime - truth[i - 1].utime);
        return Pose2::interpolate(truth[i - 1].T_world_base, truth[i].T_world_base, s);
      }
    }
    return truth.back().T_world_base;
  }
};

constexpr Utime kStart = 1'000'000'000;

std::shared_ptr<const World> room() {
  return std::make_shared<SegmentWorld>(std::vector<Segment>{
      {{-6, -6}, {6, -6}}, {{6, -6}, {6, 6}}, {{6, 6}, {-6, 6}}, {{-6, 6}, {-6, -6}}, {{1, 1}, {2, 1.5}}});
}

SimOptions squareRoute() {
  SimOptions o;
  o.world.segments_file = "room()";  // the world is passed built; its options still name one source
  o.initial_pose_xyyaw = {-4, -4, 0};
  o.route.waypoints_xy_m = {{-4, -4}, {4, -4}, {4, 4}, {-4, 4}};
  o.route.speed_mps = 0.6;
  o.lidar.range_noise_m = 0.01;
  return o;
}

Recorder run(const SimOptions& options, double seconds) {
  Simulator sim(options, room(), kStart);
  Recorder recorder;
  sim.advanceTo(kStart + secondsToUtime(seconds), recorder);
  return recorder;
}

Pose2 integrate(const std::vector<WheelTicks>& ticks, const sensors::DiffDriveParameters& p, const Pose2& start) {
  sensors::WheelOdometry odometry(p);
  for (const auto& t : ticks) odometry.update(t.utime, t.left_ticks, t.right_ticks);
  return start * odometry.pose();
}

}  // namespace

TEST_CASE("sensors run at their own rates") {
  const Recorder r = run(squareRoute(), 10.0);
  CHECK(r.scans.size() == 100);  // rplidar at 10 Hz
  // Encoders and IMU also sample on the first physics step.
  CHECK(r.ticks.size() == 501);  // encoders at 50 Hz
  CHECK(r.imu.size() == 2001);   // imu at 200 Hz
  CHECK(r.gps.empty());          // off by default
  CHECK(r.scans[1].utime - r.scans[0].utime == 100'000);
}

TEST_CASE("integrating ticks with the true parameters reproduces ground truth") {
  SimOptions o = squareRoute();
  o.effects.wheel_radius_scale_right = 1.01;
  o.effects.track_width_scale = 1.05;
  const Recorder r = run(o, 60.0);
  const Pose2 start(-4, -4, 0);
  sensors::DiffDriveParameters truth = declaredOdometry(o.robot);
  truth.wheel_radius_right_m *= 1.01;
  truth.track_width_m *= 1.05;
  const Pose2 T_truth = r.truth.back().T_world_base;
  const Pose2 with_true = integrate(r.ticks, truth, start);
  const Pose2 with_declared = integrate(r.ticks, declaredOdometry(o.robot), start);
  // Tick quantisation only: 2000 ticks per revolution.
  CHECK((with_true.translation() - T_truth.translation()).norm() < 0.02);
  CHECK(std::abs(angleDiff(with_true.yaw(), T_truth.yaw())) < degToRad(0.5));
  // The declared model drifts: that is the undeclared effect.
  CHECK((with_declared.translation() - T_truth.translation()).norm() > 0.3);
  // The published odometry is the declared-model integration.
  CHECK((start * r.odometry.back().T_odom_base).isApprox(with_declared, 1e-6));
}

TEST_CASE("ray casting from ground truth reproduces the ranges within the noise") {
  SimOptions o = squareRoute();
  o.effects.motion_distortion = false;
  const Recorder r = run(o, 20.0);
  const auto world = room();
  const LidarSpec spec = o.lidar.spec();
  double sum2 = 0;
  int n = 0;
  for (const LaserScan& scan : r.scans) {
    const Pose2 T_world_laser = r.truthAt(scan.utime) * o.lidar.declaredMount();
    for (size_t i = 0; i < scan.size(); ++i) {
      if (!scan.isValid(i)) continue;
      const double a = T_world_laser.yaw() + spec.angleOf(static_cast<int>(i));
      const auto hit = world->raycast(T_world_laser.translation(), {std::cos(a), std::sin(a)}, 20);
      REQUIRE(hit);
      sum2 += (scan.ranges_m[i] - *hit) * (scan.ranges_m[i] - *hit);
      ++n;
    }
  }
  CHECK(n > 30000);
  CHECK(std::sqrt(sum2 / n) == Approx(0.01).epsilon(0.15));
}

TEST_CASE("motion distortion spreads beam capture over the sweep") {
  SimOptions o = squareRoute();
  o.route.waypoints_xy_m.clear();
  o.lidar.range_noise_m = 0.0;
  // Captured at once, over the sweep with beam times, and over the sweep without them.
  for (int mode = 0; mode < 3; ++mode) {
    const bool distortion = mode > 0;
    o.effects.motion_distortion = mode == 1;
    o.effects.unstamped_sweep_s = mode == 2 ? 0.1 * 399 / 400 : 0.0;
    Simulator sim(o, room(), kStart);
    Recorder r;
    // Spin in place at 1 rad/s; the first beam and the last beam (one sweep later) see
    // the world from headings 0.1 rad apart when distortion is on.
    for (int k = 1; k <= 30; ++k) {
      sim.command(kStart + k * 100'000, 0.0, 1.0);
      sim.advanceTo(kStart + k * 100'000, r);
    }
    const LaserScan& scan = r.scans.back();
    CHECK(scan.time_offset_s.back() == Approx(mode == 1 ? 0.1 * 399 / 400 : 0.0));
    const Pose2 T_start = r.truthAt(scan.utime);
    double worst = 0;
    for (size_t i = 0; i < scan.size(); ++i) {
      const double a = T_start.yaw() + o.lidar.spec().angleOf(static_cast<int>(i));
      const double expected = *room()->raycast(T_start.translation(), {std::cos(a), std::sin(a)}, 20);
      if (expected > scan.range_max_m - 0.5) continue;  // beyond the sensor's reach
      worst = std::max(worst, std::abs(scan.ranges_m[i] - expected));
    }
    if (distortion) CHECK(worst > 0.1);
    else CHECK(worst < 1e-3);
  }
}

TEST_CASE("a lidar latency delays the stamps by its value") {
  SimOptions o = squareRoute();
  const Recorder ideal = run(o, 3.0);
  o.effects.lidar_latency_s = 0.05;
  const Recorder late = run(o, 3.0);
  REQUIRE(late.scans.size() >= 20);
  CHECK(late.scans[5].utime - ideal.scans[5].utime == 50'000);
  CHECK(late.scans[5].ranges_m == ideal.scans[5].ranges_m);
}

TEST_CASE("a gyro bias shows up in the IMU yaw rate") {
  SimOptions o = squareRoute();
  o.route.waypoints_xy_m.clear();
  o.effects.gyro_bias_radps = 0.01;
  const Recorder r = run(o, 5.0);
  double mean = 0;
  for (const auto& s : r.imu) mean += s.angular_velocity_radps[2] / static_cast<double>(r.imu.size());
  CHECK(mean == Approx(0.01).margin(0.0005));
}

TEST_CASE("bad commands are rejected and the robot obeys its limits") {
  SimOptions o = squareRoute();
  o.route.waypoints_xy_m.clear();
  Simulator sim(o, room(), kStart);
  CHECK_FALSE(sim.command(kStart, std::nan(""), 0.0));
  CHECK_FALSE(sim.command(kStart, 100.0, 0.0));
  CHECK_FALSE(sim.command(kStart, 0.0, -1e9));
  Recorder r;
  for (int k = 1; k <= 40; ++k) {
    CHECK(sim.command(kStart + k * 100'000, 1.9, 0.0));  // accepted, clamped to 1 m/s
    sim.advanceTo(kStart + k * 100'000, r);
  }
  for (const auto& odometry : r.odometry) CHECK(odometry.vx_mps <= o.robot.max_speed_mps + 0.02);
}

TEST_CASE("the robot follows a closed route and comes back") {
  SimOptions o = squareRoute();
  const Recorder r = run(o, 70.0);
  CHECK(r.truth.back().T_world_base.translation().x() < 0);
  // 32 m of route at 0.6 m/s with turns: done within 70 s, close to the start.
  CHECK((r.truth.back().T_world_base.translation() - Eigen::Vector2d(-4, -4)).norm() < 1.0);
}

TEST_CASE("a sonar ring reports the nearest wall in each cone") {
  SimOptions o = squareRoute();
  o.route.waypoints_xy_m.clear();
  o.initial_pose_xyyaw = {-4, -4, 0};  // 2 m from the west and south walls of the 12 m room
  o.sonar.enabled = true;
  o.sonar.count = 4;
  o.sonar.ring_radius_m = 0.2;
  o.sonar.noise_m = 0.0;
  o.sonar.range_max_m = 9.0;
  const Recorder r = run(o, 1.0);
  REQUIRE(r.sonar.size() == 11);  // 10 Hz, including the first step
  const auto& ranges = r.sonar.back().ranges_m;
  REQUIRE(ranges.size() == 4);
  CHECK(std::isinf(ranges[0]));                          // forward: the east wall, 9.8 m, beyond 9 m
  CHECK(std::isinf(ranges[1]));                          // left: the north wall, 9.8 m
  CHECK(ranges[2] == Approx(2.0 - 0.2).margin(1e-4));   // backward: the west wall at x = -6
  CHECK(ranges[3] == Approx(2.0 - 0.2).margin(1e-4));   // right: the south wall at y = -6
}

TEST_CASE("the same seed gives the same data") {
  const Recorder a = run(squareRoute(), 5.0);
  const Recorder b = run(squareRoute(), 5.0);
  CHECK(a.scans.back().ranges_m == b.scans.back().ranges_m);
  CHECK(a.imu.back().angular_velocity_radps[2] == b.imu.back().angular_velocity_radps[2]);
}

TEST_CASE("simulator options built in code with an out-of-range or non-finite value get options::Error") {
  SimOptions o = squareRoute();
  o.physics_rate_hz = 1.0;
  CHECK_THROWS_MATCHES(Simulator(o, room(), kStart), options::Error,
                       Catch::Matchers::Message("simulator options: physics_rate_hz: value 1 is out of range [10, 100000]"));
  o = squareRoute();
  o.initial_pose_xyyaw.yaw = std::nan("");
  CHECK_THROWS_MATCHES(Simulator(o, room(), kStart), options::Error,
                       Catch::Matchers::Message("simulator options: initial_pose_xyyaw[2]: expected a finite number"));
}

}  // namespace cairn::sim
