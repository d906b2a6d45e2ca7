#include "fusion/filter.h"

#include <cmath>

#include "fusion/covariance.h"

namespace cairn::fusion {

void Filter::reset(const Eigen::VectorXd& x, const Eigen::MatrixXd& P) {
  x_ = x;
  P_ = symmetrised(P);
}

bool Filter::predict(double dt) {
  const Eigen::VectorXd x = x_;
  const Eigen::MatrixXd P = P_;
  doPredict(dt);
  if (x_.allFinite() && P_.allFinite()) return true;
  x_ = x;
  P_ = P;
  return false;
}

FilterUpdate Filter::update(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::MatrixXd& R, double gate,
                            int source) {
  const Eigen::VectorXd x = x_;
  const Eigen::MatrixXd P = P_;
  FilterUpdate result = doUpdate(h, z, R, gate, source);
  if (std::isfinite(result.nis) && x_.allFinite() && P_.allFinite()) return result;
  x_ = x;
  P_ = P;
  return FilterUpdate{false, true, 0.0};
}

Eigen::VectorXd Filter::residual(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::VectorXd& z_hat) {
  Eigen::VectorXd r = z - z_hat;
  wrapAngles(r, h.angleIndices());
  return r;
}

void Filter::correct(const Eigen::MatrixXd& K, const Eigen::VectorXd& r) {
  x_ += K * r;
  wrapAngles(x_, model().angleIndices());
}

}  // namespace cairn::fusion
