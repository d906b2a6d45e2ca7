#pragma once

// The measurement model of one input: the observables it fuses, predicted from the
// state. The gyro reads the yaw rate plus its bias; other inputs see the true rate.

#include <bitset>

#include "fusion/models.h"
#include "fusion/state.h"

namespace cairn::fusion {

using ObservableMask = std::bitset<kObservableCount>;

class ObservationModel : public MeasurementModel {
 public:
  ObservationModel(ObservableMask selected, bool yaw_rate_includes_gyro_bias);
  int dimension() const override { return static_cast<int>(indices_.size()); }
  Eigen::VectorXd predict(const Eigen::VectorXd& x) const override;
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) const override;
  const std::vector<int>& angleIndices() const override { return angles_; }
  // The observables fused, in measurement order.
  const std::vector<int>& observables() const { return indices_; }

 private:
  std::vector<int> indices_;
  std::vector<int> angles_;
  bool gyro_bias_;
};

}  // namespace cairn::fusion
