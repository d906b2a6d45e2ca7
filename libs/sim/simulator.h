#pragma once

// The simulated robot world: physics at a fixed rate, each sensor at its own rate,
// outputs delivered to a SensorSink in stamp order (stamps include declared latencies).

#include <memory>
#include <map>
#include <variant>

#include "sensors/wheel_odometry.h"
#include "sim/inertial_model.h"
#include "sim/lidar_model.h"
#include "sim/people.h"
#include "sim/robot_model.h"
#include "sim/route.h"
#include "sim/sim_options.h"
#include "sim/sonar_model.h"
#include "sim/world.h"

namespace cairn::sim {

// Loads the world named by the options; throws std::runtime_error with the file and reason.
std::shared_ptr<const World> loadWorld(const WorldOptions& options);

// The nominal differential-drive parameters the robot's own base driver assumes.
sensors::DiffDriveParameters declaredOdometry(const RobotOptions& robot);

class Simulator {
 public:
  Simulator(const SimOptions& options, std::shared_ptr<const World> world, Utime start_utime);
  Simulator(const Simulator&) = delete;  // scene_ refers to crowd_
  Simulator& operator=(const Simulator&) = delete;

  // A velocity command (from CMD_VEL); returns false and ignores it when not finite or
  // beyond twice the robot's limits.
  bool command(Utime utime, double vx_mps, double yaw_rate_radps);

  // Simulates up to `utime` and hands every output stamped up to then to the sink.
  void advanceTo(Utime utime, SensorSink& sink);

  Utime now() const { return now_; }
  const Pose2& truePose() const { return T_world_base_; }
  // Where the people of `people:` are now.
  const std::vector<Eigen::Vector2d>& people() const { return crowd_.positions(); }
  int collisions() const { return collisions_; }
  bool routeDone() const { return route_.done(); }

 private:
  using Output = std::variant<LaserScan, WheelTicks, WheelOdometrySample, ImuSample, GpsFix, GroundTruth, SonarReading>;

  void step();
  void emit(Utime utime, Output output);
  void lidarStep(const Pose2& T_before, const Pose2& T_after);
  void sensorsStep(const BaseMotion& motion, double dt);
  // What sensors and bumper meet: the world, with the people where they are now.
  const World& scene() const { return crowd_.empty() ? *world_ : scene_; }

  SimOptions options_;
  std::shared_ptr<const World> world_;
  Crowd crowd_;
  WorldWithPeople scene_;
  RobotModel robot_;
  LidarModel lidar_;
  ImuModel imu_;
  GpsModel gps_;
  SonarModel sonar_;
  RouteFollower route_;
  sensors::WheelOdometry odometry_;

  Utime start_utime_, now_, dt_us_;
  Pose2 T_world_base_;
  double previous_vx_ = 0.0;
  double left_wheel_rad_ = 0.0, right_wheel_rad_ = 0.0;
  VelocityCommand last_command_;
  Utime last_command_utime_ = INT64_MIN / 2;
  int collisions_ = 0;

  Utime next_sweep_ = 0, next_encoder_ = 0, next_imu_ = 0, next_gps_ = 0, next_truth_ = 0, next_sonar_ = 0;
  Utime sweep_start_ = 0;
  int next_beam_ = -1;  // -1: no sweep in progress
  Utime last_imu_ = 0;

  // Outputs waiting for their stamp, in (stamp, emission order).
  std::map<std::pair<Utime, int64_t>, Output> queue_;
  int64_t sequence_ = 0;
};

}  // namespace cairn::sim
