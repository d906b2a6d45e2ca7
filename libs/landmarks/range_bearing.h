#pragma once

// The range-bearing observation z = (r, phi) of a point landmark p_world = (x_l, y_l) by a
// sensor mounted at T_base_sensor = (a, b, psi) on a robot at x = (x, y, theta):
//   s   = t + R(theta) (a, b)           the sensor's position in the world
//   d   = p_world - s
//   r   = |d|,  phi = atan2(d_y, d_x) - theta - psi
// and its inverse, the landmark a pose and an observation place. Jacobians are with respect to
// the plain coordinates (x, y, theta) and (x_l, y_l), as the EKF state holds them.

#include <Eigen/Core>

#include "core/pose2.h"

namespace cairn::landmarks {

struct RangeBearing {
  double range_m = 0.0;
  double bearing_rad = 0.0;  // in the sensor frame, counter-clockwise from its x axis
  Eigen::Vector2d vector() const { return {range_m, bearing_rad}; }
};

struct RangeBearingJacobians {
  Eigen::Matrix<double, 2, 3> H_pose;      // d(r, phi) / d(x, y, theta)
  Eigen::Matrix2d H_landmark;              // d(r, phi) / d(x_l, y_l)
};

struct InverseJacobians {
  Eigen::Matrix<double, 2, 3> G_pose;      // d(x_l, y_l) / d(x, y, theta)
  Eigen::Matrix2d G_observation;           // d(x_l, y_l) / d(r, phi)
};

// The predicted observation of p_world; Jacobians when `jacobians` is not null. A landmark at
// the sensor's own position (r = 0) has no bearing: its Jacobians are zero.
RangeBearing observe(const Pose2& T_world_base, const Pose2& T_base_sensor, const Eigen::Vector2d& p_world,
                     RangeBearingJacobians* jacobians = nullptr);

// The landmark that `z` places in the world; Jacobians when `jacobians` is not null.
Eigen::Vector2d landmarkFrom(const Pose2& T_world_base, const Pose2& T_base_sensor, const RangeBearing& z,
                             InverseJacobians* jacobians = nullptr);

// Innovation z - z_predicted with the bearing wrapped to [-pi, pi).
Eigen::Vector2d innovation(const RangeBearing& z, const RangeBearing& predicted);

}  // namespace cairn::landmarks
