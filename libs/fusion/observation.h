#pragma once

// One input message in library terms, and its checked form ready for a filter.

#include <optional>
#include <string>

#include "core/time.h"
#include "fusion/fusion_options.h"
#include "fusion/observation_model.h"
#include "fusion/state.h"

namespace cairn::fusion {

struct Observation {
  Utime utime = 0;
  ObservableVector z = ObservableVector::Zero();
  // Variances <= 0 on the diagonal mean "not given" (ROS uses 0 and -1).
  ObservableMatrix covariance = ObservableMatrix::Zero();
  ObservableMask present;  // what the message carries
};

struct Measurement {
  ObservationModel model;
  Eigen::VectorXd z;
  Eigen::MatrixXd R;
};

// The components both present and configured, with their covariance; nullopt with a
// reason when nothing is left or a value is not finite or the covariance is not PSD.
std::optional<Measurement> prepareMeasurement(const Observation& observation, const InputOptions& options,
                                              bool yaw_rate_includes_gyro_bias, std::string* reason);

}  // namespace cairn::fusion
