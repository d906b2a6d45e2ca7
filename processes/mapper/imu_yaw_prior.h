#pragma once

// The IMU's yaw rate as the rotation of the mapper's motion prior (gyrodometry): each
// odometry step keeps its translation, in the frame of the previous base pose, and takes
// its rotation from the gyro's yaw rate integrated over the step. Local SLAM then predicts
// each scan's rotation from the gyro, and its Ceres match holds the rotation to that
// prediction with ceres_scan_matcher.rotation_weight, as Cartographer's IMU-driven pose
// extrapolator does. Wheel odometry's heading is what slip and an uncertain track width
// spoil first; a gyro's short-term rotation is not. A step the gyro does not cover (no
// sample within max_gap_s of its ends or between them) keeps the odometry's own rotation,
// and is counted.

#include <deque>
#include <optional>
#include <utility>

#include "core/options.h"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::mapper {

struct ImuYawPriorOptions {
  bool enabled = false;
  std::string channel = "IMU";  // imu_t; its z axis along the base's (a level mount of any yaw)
  double max_gap_s = 0.05;      // the longest stretch of a step without a gyro sample
  // The gyro's own calibration, as fusion's imu.gyro_bias_radps / gyro_scale (cairn-calibrate
  // gyro_bias_scale finds them): yaw rate = (reading - bias) / scale.
  double gyro_bias_radps = 0.0;
  double gyro_scale = 1.0;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("channel", channel);
    v("max_gap_s", max_gap_s, options::Range(0.001, 1.0));
    v("gyro_bias_radps", gyro_bias_radps, options::Range(-1.0, 1.0));
    v("gyro_scale", gyro_scale, options::Range(0.5, 2.0));
  }
};

class ImuYawPrior {
 public:
  explicit ImuYawPrior(const ImuYawPriorOptions& options) : options_(options) {}

  // A gyro reading (rad/s about z); false when it is not finite or not after the last one (dropped).
  bool addRate(Utime utime, double yaw_rate_radps);
  // The odometry pose at `utime` as the prior: the odometry's steps with the gyro's rotations.
  Pose2 apply(Utime utime, const Pose2& T_odom_base);

  long stepsFromGyro() const { return steps_from_gyro_; }
  long stepsFromOdometry() const { return steps_from_odometry_; }

 private:
  // The yaw turned from t0 to t1 by the gyro, or nullopt when its samples do not cover it.
  std::optional<double> integrate(Utime t0, Utime t1) const;

  ImuYawPriorOptions options_;
  std::deque<std::pair<Utime, double>> rates_;  // (stamp, calibrated yaw rate), oldest first
  std::optional<std::pair<Utime, Pose2>> last_in_;
  Pose2 last_out_;
  long steps_from_gyro_ = 0;
  long steps_from_odometry_ = 0;
};

}  // namespace cairn::mapper
