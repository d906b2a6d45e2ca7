#include "fusion/ekf.h"

#include <Eigen/Cholesky>

#include "fusion/covariance.h"

namespace cairn::fusion {

void Ekf::doPredict(double dt) {
  const Eigen::MatrixXd F = model().jacobian(x_, dt);
  x_ = model().predict(x_, dt);
  P_ = symmetrised(F * P_ * F.transpose() + model().noise(dt));
}

FilterUpdate Ekf::doUpdate(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::MatrixXd& R, double gate,
                           int /*source*/) {
  const Eigen::MatrixXd H = h.jacobian(x_);
  const Eigen::VectorXd r = residual(h, z, h.predict(x_));
  const Eigen::MatrixXd S = H * P_ * H.transpose() + R;
  const Eigen::LDLT<Eigen::MatrixXd> S_ldlt(S);
  FilterUpdate result;
  result.nis = r.dot(S_ldlt.solve(r));
  if (!passesGate(result.nis, gate)) return result;
  const Eigen::MatrixXd K = S_ldlt.solve(H * P_).transpose();  // P H' S^-1, S and P symmetric
  correct(K, r);
  const Eigen::MatrixXd I_KH = Eigen::MatrixXd::Identity(x_.size(), x_.size()) - K * H;
  P_ = symmetrised(I_KH * P_ * I_KH.transpose() + K * R * K.transpose());
  result.accepted = true;
  return result;
}

}  // namespace cairn::fusion
