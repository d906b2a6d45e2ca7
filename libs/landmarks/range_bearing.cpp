#include "landmarks/range_bearing.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::landmarks {
namespace {

// The sensor's world position s and ds/dtheta.
void sensorPosition(const Pose2& T_world_base, const Pose2& T_base_sensor, Eigen::Vector2d* s,
                    Eigen::Vector2d* ds_dtheta) {
  const double c = std::cos(T_world_base.yaw()), si = std::sin(T_world_base.yaw());
  const double a = T_base_sensor.x(), b = T_base_sensor.y();
  *s = Eigen::Vector2d(T_world_base.x() + c * a - si * b, T_world_base.y() + si * a + c * b);
  *ds_dtheta = Eigen::Vector2d(-si * a - c * b, c * a - si * b);
}

}  // namespace

RangeBearing observe(const Pose2& T_world_base, const Pose2& T_base_sensor, const Eigen::Vector2d& p_world,
                     RangeBearingJacobians* jacobians) {
  Eigen::Vector2d s, ds_dtheta;
  sensorPosition(T_world_base, T_base_sensor, &s, &ds_dtheta);
  const Eigen::Vector2d d = p_world - s;
  const double q = d.squaredNorm();
  const double r = std::sqrt(q);
  RangeBearing z{r, wrapAngle(std::atan2(d.y(), d.x()) - T_world_base.yaw() - T_base_sensor.yaw())};
  if (!jacobians) return z;
  if (q <= 0.0) {
    jacobians->H_pose.setZero();
    jacobians->H_landmark.setZero();
    return z;
  }
  // d r / d p_world and d phi / d p_world; the sensor position enters with the opposite sign.
  const Eigen::RowVector2d dr_dp = d.transpose() / r;
  const Eigen::RowVector2d dphi_dp(-d.y() / q, d.x() / q);
  jacobians->H_landmark << dr_dp, dphi_dp;
  jacobians->H_pose.leftCols<2>() = -jacobians->H_landmark;
  jacobians->H_pose(0, 2) = -dr_dp.dot(ds_dtheta);
  jacobians->H_pose(1, 2) = -dphi_dp.dot(ds_dtheta) - 1.0;
  return z;
}

Eigen::Vector2d landmarkFrom(const Pose2& T_world_base, const Pose2& T_base_sensor, const RangeBearing& z,
                             InverseJacobians* jacobians) {
  Eigen::Vector2d s, ds_dtheta;
  sensorPosition(T_world_base, T_base_sensor, &s, &ds_dtheta);
  const double angle = T_world_base.yaw() + T_base_sensor.yaw() + z.bearing_rad;
  const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d du(-u.y(), u.x());  // du / d angle
  if (jacobians) {
    jacobians->G_pose.leftCols<2>().setIdentity();
    jacobians->G_pose.col(2) = ds_dtheta + z.range_m * du;
    jacobians->G_observation.col(0) = u;
    jacobians->G_observation.col(1) = z.range_m * du;
  }
  return s + z.range_m * u;
}

Eigen::Vector2d innovation(const RangeBearing& z, const RangeBearing& predicted) {
  return {z.range_m - predicted.range_m, angleDiff(z.bearing_rad, predicted.bearing_rad)};
}

}  // namespace cairn::landmarks
