#pragma once

// What the simulated sensors produce, as plain structs (the process turns them into
// bus messages).

#include <cstdint>

#include "core/laser_scan.h"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::sim {

struct WheelTicks {
  Utime utime = 0;
  int64_t left_ticks = 0;
  int64_t right_ticks = 0;
  int ticks_per_revolution = 0;
  double left_pwm = 0.0;
  double right_pwm = 0.0;
};

struct WheelOdometrySample {
  Utime utime = 0;
  Pose2 T_odom_base;
  double vx_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

struct ImuSample {
  Utime utime = 0;
  double angular_velocity_radps[3] = {0, 0, 0};
  double linear_acceleration_mps2[3] = {0, 0, 0};  // specific force, gravity included
  double gyro_noise_radps = 0.0;
  double accel_noise_mps2 = 0.0;
};

struct GpsFix {
  Utime utime = 0;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
  double sigma_m = 0.0;
};

struct GroundTruth {
  Utime utime = 0;
  Pose2 T_world_base;
};

// Receives simulated data in time order.
class SensorSink {
 public:
  virtual ~SensorSink() = default;
  virtual void onScan(const LaserScan& scan) = 0;
  virtual void onTicks(const WheelTicks& ticks) = 0;
  virtual void onOdometry(const WheelOdometrySample& odometry) = 0;
  virtual void onImu(const ImuSample& imu) = 0;
  virtual void onGps(const GpsFix& fix) = 0;
  virtual void onGroundTruth(const GroundTruth& truth) = 0;
  // Only sinks that care about the sonar ring override this.
  virtual void onSonar(const struct SonarReading& sonar) { (void)sonar; }
};

}  // namespace cairn::sim
