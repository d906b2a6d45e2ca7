#pragma once

#include <Eigen/Core>

namespace cairn {

// A rigid transform in SE(2). Name instances by frames, T_a_b: the pose of frame b in
// frame a, so that T_a_c = T_a_b * T_b_c and p_a = T_a_b * p_b read left to right.
//
// Jacobians use right perturbations: T (+) d = T * exp(d), d = (dx, dy, dyaw) in the
// body frame of T.
class Pose2 {
 public:
  Pose2() = default;
  Pose2(double x, double y, double yaw);
  Pose2(const Eigen::Vector2d& translation, double yaw) : Pose2(translation.x(), translation.y(), yaw) {}

  double x() const { return x_; }
  double y() const { return y_; }
  double yaw() const { return yaw_; }  // always in [-pi, pi)
  Eigen::Vector2d translation() const { return {x_, y_}; }
  Eigen::Matrix2d rotation() const;
  Eigen::Vector3d vector() const { return {x_, y_, yaw_}; }

  Pose2 operator*(const Pose2& T_b_c) const;
  Eigen::Vector2d operator*(const Eigen::Vector2d& p_b) const;
  Pose2 inverse() const;
  // this^-1 * other: the pose of `other` seen from this frame.
  Pose2 between(const Pose2& other) const { return inverse() * other; }

  // exp: (rho_x, rho_y, theta) in the Lie algebra -> SE(2); log is its inverse.
  static Pose2 exp(const Eigen::Vector3d& tangent);
  Eigen::Vector3d log() const;
  // Geodesic interpolation: a at t = 0, b at t = 1.
  static Pose2 interpolate(const Pose2& a, const Pose2& b, double t);

  // Maps body-frame perturbations of this pose to perturbations of its inverse frame.
  Eigen::Matrix3d adjoint() const;

  // Jacobians of C = A * B with respect to A and B.
  static void composeJacobians(const Pose2& A, const Pose2& B, Eigen::Matrix3d* J_A, Eigen::Matrix3d* J_B);
  // Jacobian of A^-1 with respect to A.
  static Eigen::Matrix3d inverseJacobian(const Pose2& A);
  // Jacobians of A^-1 * B with respect to A and B.
  static void betweenJacobians(const Pose2& A, const Pose2& B, Eigen::Matrix3d* J_A, Eigen::Matrix3d* J_B);
  // Jacobian of p_a = T * p_b with respect to T (2x3) and p_b (2x2).
  Eigen::Matrix<double, 2, 3> transformJacobianPose(const Eigen::Vector2d& p_b) const;

  bool isApprox(const Pose2& other, double tolerance = 1e-9) const;

  // A pose whose yaw the caller knows to be in [-pi, pi] already (read back from a file), kept
  // bit for bit: the constructor's wrapping can change the last bit.
  static Pose2 fromWrapped(double x, double y, double yaw_rad) {
    Pose2 pose;
    pose.x_ = x;
    pose.y_ = y;
    pose.yaw_ = yaw_rad;
    return pose;
  }

 private:
  double x_ = 0.0;
  double y_ = 0.0;
  double yaw_ = 0.0;
};

}  // namespace cairn
