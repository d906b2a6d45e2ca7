#pragma once

// x' = x (+) u for a pose x = (x, y, theta) and an increment u in its own frame, with the
// Jacobians an EKF propagates the covariance with (plain coordinates, not Lie perturbations).

#include <Eigen/Core>

#include "core/pose2.h"

namespace cairn::landmarks {

struct IncrementJacobians {
  Pose2 pose;            // x (+) u
  Eigen::Matrix3d F;     // d x' / d x
  Eigen::Matrix3d W;     // d x' / d u
};

IncrementJacobians composeIncrement(const Pose2& x, const Pose2& u);

}  // namespace cairn::landmarks
