#include "sim/simulator.h"

#include <cmath>
#include <stdexcept>

#include "core/angles.h"
#include "core/options_check.h"

namespace cairn::sim {
namespace {

Utime periodUs(double rate_hz) { return std::max<Utime>(1, secondsToUtime(1.0 / rate_hz)); }

}  // namespace

std::shared_ptr<const World> loadWorld(const WorldOptions& options) {
  options::check(options, "world options");  // options built in code are checked as a config is
  if (!options.map_yaml.empty()) return loadOccupancyMap(options.map_yaml);
  return std::make_shared<SegmentWorld>(loadSegmentFile(options.segments_file));
}

sensors::DiffDriveParameters declaredOdometry(const RobotOptions& robot) {
  sensors::DiffDriveParameters p;
  p.wheel_radius_left_m = p.wheel_radius_right_m = robot.wheel_radius_m;
  p.track_width_m = robot.model == "tracked" ? robot.track_width_m * robot.tracked.icr_expansion : robot.track_width_m;
  p.ticks_per_revolution = robot.ticks_per_revolution;
  return p;
}

Simulator::Simulator(const SimOptions& options, std::shared_ptr<const World> world, Utime start_utime)
    : options_(options::checked(options, "simulator options")),
      world_(std::move(world)),
      crowd_(options_.people),
      scene_(world_, crowd_),
      robot_(options.robot, options.effects),
      lidar_(options.lidar, options.effects, static_cast<uint32_t>(options.seed) * 3 + 1),
      imu_(options.imu, options.effects, static_cast<uint32_t>(options.seed) * 3 + 2),
      gps_(options.gps, static_cast<uint32_t>(options.seed) * 3 + 3),
      sonar_(options.sonar, static_cast<uint32_t>(options.seed) * 3 + 4),
      route_(options.route),
      odometry_(declaredOdometry(options.robot)),
      start_utime_(start_utime),
      now_(start_utime),
      dt_us_(periodUs(options.physics_rate_hz)),
      T_world_base_(options.initial_pose_xyyaw.pose()) {
  next_sweep_ = next_encoder_ = next_imu_ = next_gps_ = next_truth_ = next_sonar_ = last_imu_ = start_utime;
}

bool Simulator::command(Utime utime, double vx_mps, double yaw_rate_radps) {
  const RobotOptions& robot = options_.robot;
  if (!std::isfinite(vx_mps) || !std::isfinite(yaw_rate_radps) || std::abs(vx_mps) > 2 * robot.max_speed_mps + 1e-9 ||
      std::abs(yaw_rate_radps) > 2 * robot.max_yaw_rate_radps + 1e-9) {
    return false;
  }
  last_command_ = {vx_mps, yaw_rate_radps};
  last_command_utime_ = utime;
  return true;
}

void Simulator::advanceTo(Utime utime, SensorSink& sink) {
  while (now_ + dt_us_ <= utime) step();
  while (!queue_.empty() && queue_.begin()->first.first <= utime) {
    const auto node = queue_.extract(queue_.begin());
    const Output& output = node.mapped();
    std::visit(
        [&sink](const auto& o) {
          using T = std::decay_t<decltype(o)>;
          if constexpr (std::is_same_v<T, LaserScan>) sink.onScan(o);
          else if constexpr (std::is_same_v<T, WheelTicks>) sink.onTicks(o);
          else if constexpr (std::is_same_v<T, WheelOdometrySample>) sink.onOdometry(o);
          else if constexpr (std::is_same_v<T, ImuSample>) sink.onImu(o);
          else if constexpr (std::is_same_v<T, GpsFix>) sink.onGps(o);
          else if constexpr (std::is_same_v<T, SonarReading>) sink.onSonar(o);
          else sink.onGroundTruth(o);
        },
        output);
  }
}

void Simulator::emit(Utime utime, Output output) { queue_.emplace(std::make_pair(utime, sequence_++), std::move(output)); }

void Simulator::step() {
  const double dt = utimeToSeconds(dt_us_);
  if (!crowd_.empty()) crowd_.setTime(utimeToSeconds(now_ + dt_us_ - start_utime_));
  VelocityCommand cmd;
  if (now_ - last_command_utime_ <= secondsToUtime(options_.cmd_timeout_s)) {
    cmd = last_command_;
  } else if (!route_.done()) {
    cmd = route_.command(T_world_base_);
  }
  BaseMotion motion = robot_.step(cmd.vx_mps, cmd.yaw_rate_radps, dt, T_world_base_.x(), T_world_base_.y());
  const Pose2 T_before = T_world_base_;
  Pose2 T_after = T_before * Pose2::exp(Eigen::Vector3d(motion.vx_mps * dt, 0.0, motion.yaw_rate_radps * dt));
  if (!scene().isFree(T_after.translation(), options_.robot.footprint_radius_m)) {
    // A bumper stop: the base halts and the wheels do not turn.
    ++collisions_;
    robot_.stop();
    motion = BaseMotion{};
    T_after = T_before;
  }
  left_wheel_rad_ += motion.left_wheel_radps * dt;
  right_wheel_rad_ += motion.right_wheel_radps * dt;
  now_ += dt_us_;
  T_world_base_ = T_after;
  lidarStep(T_before, T_after);
  sensorsStep(motion, dt);
}

void Simulator::lidarStep(const Pose2& T_before, const Pose2& T_after) {
  const LidarSpec& spec = lidar_.spec();
  if (next_beam_ < 0 && now_ >= next_sweep_) {
    sweep_start_ = next_sweep_;
    next_sweep_ += periodUs(spec.rate_hz);
    lidar_.startSweep(sweep_start_);
    next_beam_ = 0;
  }
  if (next_beam_ < 0) return;
  const Utime step_start = now_ - dt_us_;
  while (next_beam_ < spec.num_beams) {
    const Utime beam_utime = sweep_start_ + secondsToUtime(lidar_.captureOffsetOf(next_beam_));
    if (beam_utime > now_) return;
    const double s = std::clamp(utimeToSeconds(beam_utime - step_start) / utimeToSeconds(dt_us_), 0.0, 1.0);
    lidar_.castBeam(next_beam_++, scene(), Pose2::interpolate(T_before, T_after, s));
  }
  LaserScan scan = lidar_.finishSweep();
  // Published once the sweep is complete, but stamped with its first beam (plus latency).
  const Utime publish = std::max(scan.utime, now_);
  emit(publish, std::move(scan));
  next_beam_ = -1;
}

void Simulator::sensorsStep(const BaseMotion& motion, double dt) {
  const double per_rad = options_.robot.ticks_per_revolution / (2.0 * kPi);
  if (now_ >= next_encoder_) {
    next_encoder_ += periodUs(options_.encoder_rate_hz);
    WheelTicks ticks;
    ticks.utime = now_ + secondsToUtime(options_.effects.odom_latency_s);
    ticks.left_ticks = static_cast<int64_t>(std::floor(left_wheel_rad_ * per_rad));
    ticks.right_ticks = static_cast<int64_t>(std::floor(right_wheel_rad_ * per_rad));
    ticks.ticks_per_revolution = options_.robot.ticks_per_revolution;
    ticks.left_pwm = motion.left_pwm;
    ticks.right_pwm = motion.right_pwm;
    odometry_.update(ticks.utime, ticks.left_ticks, ticks.right_ticks);
    emit(ticks.utime, ticks);
    emit(ticks.utime, WheelOdometrySample{ticks.utime, odometry_.pose(), odometry_.twist().vx_mps,
                                          odometry_.twist().yaw_rate_radps});
  }
  if (options_.imu.enabled && now_ >= next_imu_) {
    next_imu_ += periodUs(options_.imu.rate_hz);
    const double accel_x = (motion.vx_mps - previous_vx_) / dt;
    const ImuSample imu = imu_.sample(now_, motion.yaw_rate_radps, accel_x, motion.vx_mps * motion.yaw_rate_radps,
                                      utimeToSeconds(now_ - last_imu_));
    last_imu_ = now_;
    emit(imu.utime, imu);
  }
  previous_vx_ = motion.vx_mps;
  if (options_.gps.enabled && now_ >= next_gps_) {
    next_gps_ += periodUs(options_.gps.rate_hz);
    if (auto fix = gps_.sample(now_, utimeToSeconds(now_ - start_utime_), T_world_base_.translation())) emit(now_, *fix);
  }
  if (options_.sonar.enabled && now_ >= next_sonar_) {
    next_sonar_ += periodUs(options_.sonar.rate_hz);
    emit(now_, sonar_.measure(now_, scene(), T_world_base_));
  }
  if (now_ >= next_truth_) {
    next_truth_ += periodUs(options_.ground_truth_rate_hz);
    emit(now_, GroundTruth{now_, T_world_base_});
  }
}

}  // namespace cairn::sim
