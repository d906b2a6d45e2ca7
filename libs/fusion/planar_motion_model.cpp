#include "fusion/planar_motion_model.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::fusion {

PlanarMotionModel::PlanarMotionModel(const StateVector& noise_density) : noise_density_(noise_density) {}

Eigen::VectorXd PlanarMotionModel::predict(const Eigen::VectorXd& x, double dt) const {
  const double c = std::cos(x(kYaw)), s = std::sin(x(kYaw));
  Eigen::VectorXd next = x;
  next(kX) += (c * x(kVx) - s * x(kVy)) * dt;
  next(kY) += (s * x(kVx) + c * x(kVy)) * dt;
  next(kYaw) = wrapAngle(x(kYaw) + x(kYawRate) * dt);
  next(kVx) += x(kAx) * dt;
  return next;
}

Eigen::MatrixXd PlanarMotionModel::jacobian(const Eigen::VectorXd& x, double dt) const {
  const double c = std::cos(x(kYaw)), s = std::sin(x(kYaw));
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(kStateSize, kStateSize);
  F(kX, kYaw) = (-s * x(kVx) - c * x(kVy)) * dt;
  F(kX, kVx) = c * dt;
  F(kX, kVy) = -s * dt;
  F(kY, kYaw) = (c * x(kVx) - s * x(kVy)) * dt;
  F(kY, kVx) = s * dt;
  F(kY, kVy) = c * dt;
  F(kYaw, kYawRate) = dt;
  F(kVx, kAx) = dt;
  return F;
}

Eigen::MatrixXd PlanarMotionModel::noise(double dt) const {
  return Eigen::MatrixXd((noise_density_ * std::abs(dt)).asDiagonal());
}

}  // namespace cairn::fusion
