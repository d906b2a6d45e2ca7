#include "fusion/observation_model.h"

namespace cairn::fusion {
namespace {

// The state component an observable reads directly (kObsAy is the product vx * yaw rate).
constexpr int kDirectState[kObservableCount] = {kX, kY, kYaw, kVx, kVy, kYawRate, kAx, -1};

}  // namespace

ObservationModel::ObservationModel(ObservableMask selected, bool yaw_rate_includes_gyro_bias)
    : gyro_bias_(yaw_rate_includes_gyro_bias) {
  for (int i = 0; i < kObservableCount; ++i) {
    if (!selected.test(static_cast<size_t>(i))) continue;
    if (i == kObsYaw) angles_.push_back(static_cast<int>(indices_.size()));
    indices_.push_back(i);
  }
}

Eigen::VectorXd ObservationModel::predict(const Eigen::VectorXd& x) const {
  Eigen::VectorXd z(dimension());
  for (int row = 0; row < dimension(); ++row) {
    const int observable = indices_[static_cast<size_t>(row)];
    if (observable == kObsAy) {
      z(row) = x(kVx) * x(kYawRate);
    } else {
      z(row) = x(kDirectState[observable]);
      if (observable == kObsYawRate && gyro_bias_) z(row) += x(kGyroBias);
    }
  }
  return z;
}

Eigen::MatrixXd ObservationModel::jacobian(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dimension(), x.size());
  for (int row = 0; row < dimension(); ++row) {
    const int observable = indices_[static_cast<size_t>(row)];
    if (observable == kObsAy) {
      H(row, kVx) = x(kYawRate);
      H(row, kYawRate) = x(kVx);
    } else {
      H(row, kDirectState[observable]) = 1.0;
      if (observable == kObsYawRate && gyro_bias_) H(row, kGyroBias) = 1.0;
    }
  }
  return H;
}

}  // namespace cairn::fusion
