#include "core/pose2.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/angles.h"

namespace cairn {
namespace {

// sin(t)/t and (1 - cos(t))/t, with Taylor series near zero.
void leftJacobianTerms(double theta, double* a, double* b) {
  if (std::abs(theta) < 1e-6) {
    const double t2 = theta * theta;
    *a = 1.0 - t2 / 6.0;
    *b = theta / 2.0 - theta * t2 / 24.0;
  } else {
    *a = std::sin(theta) / theta;
    *b = (1.0 - std::cos(theta)) / theta;
  }
}

}  // namespace

Pose2::Pose2(double x, double y, double yaw) : x_(x), y_(y), yaw_(wrapAngle(yaw)) {}

Eigen::Matrix2d Pose2::rotation() const { return Eigen::Rotation2Dd(yaw_).toRotationMatrix(); }

Pose2 Pose2::operator*(const Pose2& T_b_c) const {
  const Eigen::Vector2d t = translation() + rotation() * T_b_c.translation();
  return Pose2(t.x(), t.y(), yaw_ + T_b_c.yaw_);
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& p_b) const { return translation() + rotation() * p_b; }

Pose2 Pose2::inverse() const {
  const Eigen::Vector2d t = -(rotation().transpose() * translation());
  return Pose2(t.x(), t.y(), -yaw_);
}

Pose2 Pose2::exp(const Eigen::Vector3d& tangent) {
  double a = 0.0;
  double b = 0.0;
  leftJacobianTerms(tangent.z(), &a, &b);
  const double x = a * tangent.x() - b * tangent.y();
  const double y = b * tangent.x() + a * tangent.y();
  return Pose2(x, y, tangent.z());
}

Eigen::Vector3d Pose2::log() const {
  double a = 0.0;
  double b = 0.0;
  leftJacobianTerms(yaw_, &a, &b);
  // Invert V = [a -b; b a].
  const double det = a * a + b * b;
  const double rho_x = (a * x_ + b * y_) / det;
  const double rho_y = (-b * x_ + a * y_) / det;
  return {rho_x, rho_y, yaw_};
}

Pose2 Pose2::interpolate(const Pose2& a, const Pose2& b, double t) {
  return a * Pose2::exp(t * a.between(b).log());
}

Eigen::Matrix3d Pose2::adjoint() const {
  Eigen::Matrix3d adj = Eigen::Matrix3d::Identity();
  adj.topLeftCorner<2, 2>() = rotation();
  adj(0, 2) = y_;
  adj(1, 2) = -x_;
  return adj;
}

void Pose2::composeJacobians(const Pose2& /*A*/, const Pose2& B, Eigen::Matrix3d* J_A, Eigen::Matrix3d* J_B) {
  if (J_A) *J_A = B.inverse().adjoint();
  if (J_B) *J_B = Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d Pose2::inverseJacobian(const Pose2& A) { return -A.adjoint(); }

void Pose2::betweenJacobians(const Pose2& A, const Pose2& B, Eigen::Matrix3d* J_A, Eigen::Matrix3d* J_B) {
  if (J_A) *J_A = -B.inverse().adjoint() * A.adjoint();
  if (J_B) *J_B = Eigen::Matrix3d::Identity();
}

Eigen::Matrix<double, 2, 3> Pose2::transformJacobianPose(const Eigen::Vector2d& p_b) const {
  Eigen::Matrix<double, 2, 3> J;
  J.leftCols<2>() = rotation();
  J.col(2) = rotation() * Eigen::Vector2d(-p_b.y(), p_b.x());
  return J;
}

bool Pose2::isApprox(const Pose2& other, double tolerance) const {
  return std::abs(x_ - other.x_) <= tolerance && std::abs(y_ - other.y_) <= tolerance &&
         std::abs(angleDiff(yaw_, other.yaw_)) <= tolerance;
}

}  // namespace cairn
