#include "fusion/ukf.h"

#include <Eigen/Cholesky>

#include "fusion/covariance.h"

namespace cairn::fusion {

void Ukf::doPredict(double dt) {
  const auto f = [this, dt](const Eigen::VectorXd& x) { return model().predict(x, dt); };
  const auto& angles = model().angleIndices();
  const UnscentedEstimate predicted = unscentedTransform(x_, P_, f, sigma_, angles, angles);
  x_ = predicted.mean;
  P_ = symmetrised(predicted.covariance + processNoise(dt));
}

FilterUpdate Ukf::doUpdate(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::MatrixXd& R, double gate,
                           int source) {
  const auto f = [&h](const Eigen::VectorXd& x) { return h.predict(x); };
  const UnscentedEstimate predicted = unscentedTransform(x_, P_, f, sigma_, model().angleIndices(), h.angleIndices());
  Correction correction;
  correction.innovation = residual(h, z, predicted.mean);
  correction.predicted_spread = predicted.covariance;
  correction.innovation_cov = predicted.covariance + measurementNoise(source, R);
  const Eigen::LDLT<Eigen::MatrixXd> S_ldlt(correction.innovation_cov);
  FilterUpdate result;
  result.nis = correction.innovation.dot(S_ldlt.solve(correction.innovation));
  if (!passesGate(result.nis, gate)) return result;
  correction.gain = S_ldlt.solve(predicted.cross.transpose()).transpose();  // Pxz S^-1
  correct(correction.gain, correction.innovation);
  P_ = symmetrised(P_ - correction.gain * correction.innovation_cov * correction.gain.transpose());
  adapt(source, correction);
  result.accepted = true;
  return result;
}

}  // namespace cairn::fusion
