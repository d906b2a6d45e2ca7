#include "markers/odometry_filter.h"

#include <cmath>

#include <Eigen/Dense>

#include "core/angles.h"

namespace cairn::markers {
namespace {

// x (+) d in the field frame's (x, y, yaw): the Jacobians with respect to x and to d.
void composeJacobians(const Pose2& x, const Pose2& d, Eigen::Matrix3d* F, Eigen::Matrix3d* G) {
  const double c = std::cos(x.yaw()), s = std::sin(x.yaw());
  *F << 1, 0, -s * d.x() - c * d.y(),  //
      0, 1, c * d.x() - s * d.y(),     //
      0, 0, 1;
  *G << c, -s, 0,  //
      s, c, 0,     //
      0, 0, 1;
}

bool finite(const Pose2& pose) { return pose.vector().allFinite(); }

}  // namespace

bool OdometryFilter::addOdometry(const Pose2& T_odom_base) {
  if (!finite(T_odom_base)) return false;
  if (!odom_) {
    odom_ = T_odom_base;
    return true;
  }
  const Pose2 delta = odom_->between(T_odom_base);
  odom_ = T_odom_base;
  if (!valid_) return true;
  Eigen::Matrix3d F, G;
  composeJacobians(x_, delta, &F, &G);
  const double distance = delta.translation().norm();
  const Eigen::Vector3d q(options_.sigma_xy_per_sqrt_m * options_.sigma_xy_per_sqrt_m * distance,
                          options_.sigma_xy_per_sqrt_m * options_.sigma_xy_per_sqrt_m * distance,
                          options_.sigma_yaw_per_sqrt_m * options_.sigma_yaw_per_sqrt_m * distance +
                              options_.sigma_yaw_per_sqrt_rad * options_.sigma_yaw_per_sqrt_rad * std::abs(delta.yaw()));
  P_ = F * P_ * F.transpose() + G * q.asDiagonal() * G.transpose();
  x_ = x_ * delta;
  return true;
}

Eigen::Matrix3d OdometryFilter::markerCovariance(const Eigen::Matrix3d& covariance) const {
  Eigen::Matrix3d R = 0.5 * (covariance + covariance.transpose());
  const double xy = options_.min_marker_sigma_xy_m * options_.min_marker_sigma_xy_m;
  const double yaw = options_.min_marker_sigma_yaw_rad * options_.min_marker_sigma_yaw_rad;
  // Adding the floor keeps R positive definite even when the localizer's is singular.
  R += Eigen::Vector3d(xy, xy, yaw).asDiagonal();
  return R;
}

bool OdometryFilter::addMarkerPose(const Pose2& T_map_base_then, const Eigen::Matrix3d& covariance,
                                   const Pose2& T_odom_base_then, Update* update) {
  if (!odom_ || !finite(T_map_base_then) || !finite(T_odom_base_then) || !covariance.allFinite()) return false;
  // The marker pose carried to the newest odometry stamp.
  const Pose2 delta = T_odom_base_then.between(*odom_);
  Eigen::Matrix3d F, G;
  composeJacobians(T_map_base_then, delta, &F, &G);
  const Pose2 z = T_map_base_then * delta;
  const Eigen::Matrix3d R = F * markerCovariance(covariance) * F.transpose();
  const Pose2 T_map_odom_implied = T_map_base_then * T_odom_base_then.inverse();
  if (!valid_) {
    *update = considerReset(z, R, T_map_odom_implied);
    return true;
  }
  const Eigen::Vector3d y(z.x() - x_.x(), z.y() - x_.y(), angleDiff(z.yaw(), x_.yaw()));
  const Eigen::Matrix3d S = P_ + R;
  const Eigen::Matrix3d S_inv = S.inverse();
  if (!S_inv.allFinite() || y.dot(S_inv * y) > options_.gate_chi2) {
    ++rejected_;
    *update = considerReset(z, R, T_map_odom_implied);
    if (*update == Update::kWaiting) *update = Update::kRejected;
    return true;
  }
  const Eigen::Matrix3d K = P_ * S_inv;
  const Eigen::Vector3d dx = K * y;
  x_ = Pose2(x_.x() + dx.x(), x_.y() + dx.y(), x_.yaw() + dx.z());
  const Eigen::Matrix3d I_K = Eigen::Matrix3d::Identity() - K;
  P_ = I_K * P_ * I_K.transpose() + K * R * K.transpose();  // Joseph form: stays symmetric positive
  candidate_T_map_odom_.reset();
  agreeing_ = 0;
  ++corrections_;
  *update = Update::kCorrected;
  return true;
}

OdometryFilter::Update OdometryFilter::considerReset(const Pose2& z, const Eigen::Matrix3d& R,
                                                     const Pose2& T_map_odom_implied) {
  const bool agrees =
      candidate_T_map_odom_ &&
      (candidate_T_map_odom_->translation() - T_map_odom_implied.translation()).norm() <= options_.agree_distance_m &&
      std::abs(angleDiff(candidate_T_map_odom_->yaw(), T_map_odom_implied.yaw())) <= options_.agree_yaw_rad;
  agreeing_ = agrees ? agreeing_ + 1 : 1;
  candidate_T_map_odom_ = T_map_odom_implied;
  if (agreeing_ < options_.agree_before_reset) return Update::kWaiting;
  if (valid_) ++resets_;
  valid_ = true;
  x_ = z;
  P_ = R;
  candidate_T_map_odom_.reset();
  agreeing_ = 0;
  return Update::kStarted;
}

bool OdometryFilter::reset(const Pose2& T_map_base, const Eigen::Matrix3d& covariance) {
  if (!odom_ || !finite(T_map_base) || !covariance.allFinite()) return false;
  valid_ = true;
  x_ = T_map_base;
  P_ = markerCovariance(covariance);
  candidate_T_map_odom_.reset();
  agreeing_ = 0;
  return true;
}

}  // namespace cairn::markers
