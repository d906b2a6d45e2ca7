#pragma once

// Linear models for filter tests: x' = F x, z = H x, with fixed noise.

#include "fusion/models.h"

namespace cairn::fusion::testing {

class LinearProcess : public ProcessModel {
 public:
  LinearProcess(Eigen::MatrixXd F, Eigen::MatrixXd Q) : F_(std::move(F)), Q_(std::move(Q)) {}
  int dimension() const override { return static_cast<int>(F_.rows()); }
  Eigen::VectorXd predict(const Eigen::VectorXd& x, double) const override { return F_ * x; }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd&, double) const override { return F_; }
  Eigen::MatrixXd noise(double) const override { return Q_; }
  const std::vector<int>& angleIndices() const override { return none_; }

 private:
  Eigen::MatrixXd F_, Q_;
  std::vector<int> none_;
};

class LinearMeasurement : public MeasurementModel {
 public:
  explicit LinearMeasurement(Eigen::MatrixXd H) : H_(std::move(H)) {}
  int dimension() const override { return static_cast<int>(H_.rows()); }
  Eigen::VectorXd predict(const Eigen::VectorXd& x) const override { return H_ * x; }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd&) const override { return H_; }
  const std::vector<int>& angleIndices() const override { return none_; }

 private:
  Eigen::MatrixXd H_;
  std::vector<int> none_;
};

}  // namespace cairn::fusion::testing
