#pragma once

// Adaptive UKF: the process noise and each input's measurement noise are re-estimated
// online from the innovations (Sage-Husa with a forgetting factor b). After the k-th
// update of an estimate, with d_k = (1 - b) / (1 - b^(k+1)):
//   R_k = (1 - d_k) R_{k-1} + d_k (e e' - Pzz)
//   Q_k = Q_{k-1} + d_k K (e e' - S) K'      (as a density, per second of prediction)
// Both are symmetrised and clamped relative to their nominal values so they stay
// positive definite and bounded.

#include <map>

#include "fusion/ukf.h"

namespace cairn::fusion {

struct AdaptiveOptions {
  double forgetting_factor = 0.98;  // b: memory of about 1 / (1 - b) updates
  bool adapt_process_noise = true;
  bool adapt_measurement_noise = true;
  double min_ratio = 0.1;   // estimates stay within [min_ratio, max_ratio] x nominal
  double max_ratio = 100.0;
  template <class V> void visit(V& v) {
    v("forgetting_factor", forgetting_factor, options::Range(0.5, 0.9999));
    v("adapt_process_noise", adapt_process_noise);
    v("adapt_measurement_noise", adapt_measurement_noise);
    v("min_ratio", min_ratio, options::Range(1e-6, 1.0));
    v("max_ratio", max_ratio, options::Range(1.0, 1e6));
  }
};

class AdaptiveUkf : public Ukf {
 public:
  AdaptiveUkf(std::shared_ptr<const ProcessModel> model, SigmaPointOptions sigma, AdaptiveOptions adaptive);
  const char* name() const override { return "aukf"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<AdaptiveUkf>(*this); }

  // The current estimates: R of one input (empty before its first update), Q per second.
  Eigen::MatrixXd measurementNoiseEstimate(int source) const;
  const Eigen::MatrixXd& processNoiseDensity() const { return q_density_; }

 protected:
  Eigen::MatrixXd processNoise(double dt) override;
  Eigen::MatrixXd measurementNoise(int source, const Eigen::MatrixXd& R) override;
  void adapt(int source, const Correction& correction) override;

 private:
  struct Estimate {
    Eigen::MatrixXd value;
    Eigen::MatrixXd nominal;
    int64_t updates = 0;
  };
  double weight(int64_t updates) const;

  AdaptiveOptions options_;
  Eigen::MatrixXd q_density_, q_nominal_;
  int64_t q_updates_ = 0;
  double last_dt_ = 0.0;
  std::map<int, Estimate> r_;
};

}  // namespace cairn::fusion
