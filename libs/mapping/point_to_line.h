#pragma once

#include <cmath>

#include <Eigen/Core>

namespace cairn::mapping {

// Gauss-Newton normal equations of Huber-weighted point-to-line distances over a 2D pose
// (x, y, yaw), as the scan-to-scan matcher's ICP and the particle filter's line refinement
// build them.
struct PointToLineSystem {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  int count = 0;

  // Adds the distance `residual`, along the line's unit `normal`, of the scan point `q`
  // (scan frame) placed at the pose whose yaw has cosine `c` and sine `s`.
  void add(const Eigen::Vector2d& q, double c, double s, const Eigen::Vector2d& normal, double residual, double huber_m) {
    const Eigen::Vector3d J(normal.x(), normal.y(), normal.dot(Eigen::Vector2d(-s * q.x() - c * q.y(), c * q.x() - s * q.y())));
    const double w = std::abs(residual) <= huber_m ? 1.0 : huber_m / std::abs(residual);
    H += w * J * J.transpose();
    g += w * residual * J;
    ++count;
  }
};

}  // namespace cairn::mapping
