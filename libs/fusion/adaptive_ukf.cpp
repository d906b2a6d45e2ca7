#include "fusion/adaptive_ukf.h"

#include <cmath>

#include "fusion/covariance.h"

namespace cairn::fusion {

AdaptiveUkf::AdaptiveUkf(std::shared_ptr<const ProcessModel> model, SigmaPointOptions sigma, AdaptiveOptions adaptive)
    : Ukf(std::move(model), sigma), options_(adaptive) {
  q_nominal_ = Ukf::processNoise(1.0);
  q_density_ = q_nominal_;
}

double AdaptiveUkf::weight(int64_t updates) const {
  const double b = options_.forgetting_factor;
  return (1.0 - b) / (1.0 - std::pow(b, static_cast<double>(updates + 1)));
}

Eigen::MatrixXd AdaptiveUkf::measurementNoiseEstimate(int source) const {
  const auto it = r_.find(source);
  return it == r_.end() ? Eigen::MatrixXd() : it->second.value;
}

Eigen::MatrixXd AdaptiveUkf::processNoise(double dt) {
  last_dt_ = std::abs(dt);
  return q_density_ * last_dt_;
}

Eigen::MatrixXd AdaptiveUkf::measurementNoise(int source, const Eigen::MatrixXd& R) {
  if (!options_.adapt_measurement_noise) return R;
  auto it = r_.find(source);
  // An input whose layout changed (other components present) starts over.
  if (it == r_.end() || it->second.value.rows() != R.rows()) it = r_.insert_or_assign(source, Estimate{R, R, 0}).first;
  return it->second.value;
}

void AdaptiveUkf::adapt(int source, const Correction& c) {
  const Eigen::MatrixXd ee = c.innovation * c.innovation.transpose();
  if (options_.adapt_measurement_noise) {
    Estimate& r = r_.at(source);
    const double d = weight(r.updates++);
    r.value = clampRelativeTo((1.0 - d) * r.value + d * (ee - c.predicted_spread), r.nominal, options_.min_ratio,
                              options_.max_ratio);
  }
  if (options_.adapt_process_noise && last_dt_ > 0.0) {
    const double d = weight(q_updates_++);
    const Eigen::MatrixXd step = c.gain * (ee - c.innovation_cov) * c.gain.transpose() / last_dt_;
    q_density_ = clampRelativeTo(q_density_ + d * step, q_nominal_, options_.min_ratio, options_.max_ratio);
  }
}

}  // namespace cairn::fusion
