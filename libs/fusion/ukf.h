#pragma once

#include "fusion/filter.h"
#include "fusion/unscented_transform.h"

namespace cairn::fusion {

// Unscented Kalman filter: sigma points through the process and measurement models.
// The noise covariances come through virtual hooks so that the adaptive filter can
// substitute its estimates.
class Ukf : public Filter {
 public:
  Ukf(std::shared_ptr<const ProcessModel> model, SigmaPointOptions sigma) : Filter(std::move(model)), sigma_(sigma) {}
  const char* name() const override { return "ukf"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<Ukf>(*this); }

 protected:
  // What one measurement update computed, for adaptation.
  struct Correction {
    Eigen::VectorXd innovation;          // z - z_hat before the update
    Eigen::MatrixXd predicted_spread;    // Pzz without R
    Eigen::MatrixXd innovation_cov;      // S = Pzz + R
    Eigen::MatrixXd gain;                // K
  };

  void doPredict(double dt) override;
  FilterUpdate doUpdate(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::MatrixXd& R, double gate,
                        int source) override;

  virtual Eigen::MatrixXd processNoise(double dt) { return model().noise(dt); }
  virtual Eigen::MatrixXd measurementNoise(int /*source*/, const Eigen::MatrixXd& R) { return R; }
  // Called after every accepted update.
  virtual void adapt(int /*source*/, const Correction& /*correction*/) {}

 private:
  SigmaPointOptions sigma_;
};

}  // namespace cairn::fusion
