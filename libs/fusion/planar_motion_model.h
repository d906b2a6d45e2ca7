#pragma once

// Constant velocity and yaw rate in the body frame, constant forward acceleration,
// constant gyro bias; each driven by white noise of the given spectral density.

#include "fusion/models.h"
#include "fusion/state.h"

namespace cairn::fusion {

class PlanarMotionModel : public ProcessModel {
 public:
  // noise_density: per state component, variance added per second.
  explicit PlanarMotionModel(const StateVector& noise_density);
  int dimension() const override { return kStateSize; }
  Eigen::VectorXd predict(const Eigen::VectorXd& x, double dt) const override;
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x, double dt) const override;
  Eigen::MatrixXd noise(double dt) const override;
  const std::vector<int>& angleIndices() const override { return angles_; }

 private:
  StateVector noise_density_;
  std::vector<int> angles_{kYaw};
};

}  // namespace cairn::fusion
