#include "markers/odometry_model.h"

#include <cmath>

namespace cairn::markers {

Pose2 OdometryModel::step(const Pose2& T_map_base) {
  if (!last_truth_) {
    last_truth_ = T_map_base;
    return T_odom_base_;
  }
  const Pose2 delta = last_truth_->between(T_map_base);
  last_truth_ = T_map_base;
  const double distance = delta.translation().norm();
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma_xy = noise_.sigma_xy_per_sqrt_m * std::sqrt(distance);
  const double sigma_yaw = std::hypot(noise_.sigma_yaw_per_sqrt_m * std::sqrt(distance),
                                      noise_.sigma_yaw_per_sqrt_rad * std::sqrt(std::abs(delta.yaw())));
  const double dx = (1.0 + noise_.scale_error) * delta.x() + sigma_xy * normal(rng_);
  const double dy = (1.0 + noise_.scale_error) * delta.y() + sigma_xy * normal(rng_);
  const double dyaw = delta.yaw() + noise_.yaw_drift_rad_per_m * distance + sigma_yaw * normal(rng_);
  T_odom_base_ = T_odom_base_ * Pose2(dx, dy, dyaw);
  return T_odom_base_;
}

}  // namespace cairn::markers
