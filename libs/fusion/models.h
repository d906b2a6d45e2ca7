#pragma once

// The two model interfaces every filter runs on. The robot's planar model implements
// them (planar_motion_model.h, observation_model.h); tests plug in linear ones.

#include <vector>

#include <Eigen/Core>

namespace cairn::fusion {

class ProcessModel {
 public:
  virtual ~ProcessModel() = default;
  virtual int dimension() const = 0;
  // x(t + dt) from x(t), noise-free.
  virtual Eigen::VectorXd predict(const Eigen::VectorXd& x, double dt) const = 0;
  // d predict / d x at x.
  virtual Eigen::MatrixXd jacobian(const Eigen::VectorXd& x, double dt) const = 0;
  // Process noise covariance accumulated over dt.
  virtual Eigen::MatrixXd noise(double dt) const = 0;
  // State components that are angles (wrapped, averaged on the circle).
  virtual const std::vector<int>& angleIndices() const = 0;
};

class MeasurementModel {
 public:
  virtual ~MeasurementModel() = default;
  virtual int dimension() const = 0;
  virtual Eigen::VectorXd predict(const Eigen::VectorXd& x) const = 0;
  virtual Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) const = 0;
  // Measurement components that are angles (their residuals wrap).
  virtual const std::vector<int>& angleIndices() const = 0;
};

// Wraps the listed components of v to [-pi, pi).
void wrapAngles(Eigen::VectorXd& v, const std::vector<int>& angle_indices);

}  // namespace cairn::fusion
