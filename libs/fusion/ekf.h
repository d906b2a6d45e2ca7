#pragma once

#include "fusion/filter.h"

namespace cairn::fusion {

// Extended Kalman filter: linearises the models at the current estimate; Joseph-form
// covariance update.
class Ekf : public Filter {
 public:
  explicit Ekf(std::shared_ptr<const ProcessModel> model) : Filter(std::move(model)) {}
  const char* name() const override { return "ekf"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<Ekf>(*this); }

 protected:
  void doPredict(double dt) override;
  FilterUpdate doUpdate(const MeasurementModel& h, const Eigen::VectorXd& z, const Eigen::MatrixXd& R, double gate,
                        int source) override;
};

}  // namespace cairn::fusion
