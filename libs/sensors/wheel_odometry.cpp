#include "sensors/wheel_odometry.h"

#include <Eigen/Core>

#include "core/angles.h"

namespace cairn::sensors {

std::pair<double, double> WheelOdometry::increment(const DiffDriveParameters& p, int64_t d_left, int64_t d_right) {
  const double per_tick = 2.0 * kPi / p.ticks_per_revolution;
  const double left_m = static_cast<double>(d_left) * per_tick * p.wheel_radius_left_m;
  const double right_m = static_cast<double>(d_right) * per_tick * p.wheel_radius_right_m;
  return {0.5 * (left_m + right_m), (right_m - left_m) / p.track_width_m};
}

const Pose2& WheelOdometry::update(Utime utime, int64_t left_ticks, int64_t right_ticks) {
  if (last_left_) {
    const auto [distance, dyaw] = increment(parameters_, left_ticks - *last_left_, right_ticks - *last_right_);
    // Exact for a constant-curvature arc between samples.
    T_odom_base_ = T_odom_base_ * Pose2::exp(Eigen::Vector3d(distance, 0.0, dyaw));
    const double dt = utimeToSeconds(utime - last_utime_);
    if (dt > 0) twist_ = {distance / dt, dyaw / dt};
  }
  last_left_ = left_ticks;
  last_right_ = right_ticks;
  last_utime_ = utime;
  return T_odom_base_;
}

}  // namespace cairn::sensors
