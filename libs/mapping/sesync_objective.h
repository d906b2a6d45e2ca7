#pragma once

#include <ceres/cost_function.h>

#include "mapping/pose_graph_2d.h"

namespace cairn::mapping {

// SE-Sync's isotropic weights from a g2o information matrix (read_g2o_file, 2D case):
// kappa = information(yaw, yaw); tau = 2 / trace(translation covariance).
struct IsotropicWeights {
  double kappa = 0.0;
  double tau = 0.0;
};
IsotropicWeights seSyncWeights(const Eigen::Matrix3d& information);

// SE-Sync's Problem 1 objective (IJRR 2019 convention, no factor 1/2):
// sum kappa ||R_j - R_i R_ij||_F^2 + tau ||t_j - t_i - R_i t_ij||^2. Vertices must all exist.
double seSyncObjective(const Graph2d& graph);

// The same objective as Ceres residuals (cost = objective / 2), to minimise it directly.
ceres::CostFunction* newSeSyncCost(const GraphEdge& edge);

}  // namespace cairn::mapping
