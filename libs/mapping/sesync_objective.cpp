#include "mapping/sesync_objective.h"

#include <cmath>
#include <unordered_map>

#include <ceres/autodiff_cost_function.h>
#include <Eigen/LU>

namespace cairn::mapping {

IsotropicWeights seSyncWeights(const Eigen::Matrix3d& information) {
  const Eigen::Matrix2d translation_covariance = information.topLeftCorner<2, 2>().inverse();
  return {information(2, 2), 2.0 / translation_covariance.trace()};
}

namespace {

// Residuals sqrt(2 kappa) ((cos, sin)(theta_j) - (cos, sin)(theta_i + theta_ij)) and
// sqrt(tau) (t_j - t_i - R_i t_ij), whose squares sum to the edge's objective term.
struct SeSyncResidual {
  Pose2 T_i_j;
  double sqrt_2_kappa;
  double sqrt_tau;
  template <class T> bool operator()(const T* const pose_i, const T* const pose_j, T* residual) const {
    using std::cos;
    using std::sin;
    const T predicted_yaw = pose_i[2] + T(T_i_j.yaw());
    residual[0] = sqrt_2_kappa * (cos(pose_j[2]) - cos(predicted_yaw));
    residual[1] = sqrt_2_kappa * (sin(pose_j[2]) - sin(predicted_yaw));
    const T c = cos(pose_i[2]);
    const T s = sin(pose_i[2]);
    residual[2] = sqrt_tau * (pose_j[0] - pose_i[0] - (c * T_i_j.x() - s * T_i_j.y()));
    residual[3] = sqrt_tau * (pose_j[1] - pose_i[1] - (s * T_i_j.x() + c * T_i_j.y()));
    return true;
  }
};

}  // namespace

ceres::CostFunction* newSeSyncCost(const GraphEdge& edge) {
  const IsotropicWeights w = seSyncWeights(edge.information);
  return new ceres::AutoDiffCostFunction<SeSyncResidual, 4, 3, 3>(
      new SeSyncResidual{edge.T_from_to, std::sqrt(2.0 * w.kappa), std::sqrt(w.tau)});
}

double seSyncObjective(const Graph2d& graph) {
  std::unordered_map<int64_t, const Pose2*> pose;
  for (const auto& vertex : graph.vertices) pose.emplace(vertex.id, &vertex.pose);
  double total = 0.0;
  for (const auto& edge : graph.edges) {
    const Pose2& T_i = *pose.at(edge.from);
    const Pose2& T_j = *pose.at(edge.to);
    const IsotropicWeights w = seSyncWeights(edge.information);
    // ||R_j - R_i R_ij||_F^2 = 4 (1 - cos(theta_j - theta_i - theta_ij)) in 2D.
    const double rotation = 4.0 * (1.0 - std::cos(T_j.yaw() - T_i.yaw() - edge.T_from_to.yaw()));
    const Eigen::Vector2d translation = T_j.translation() - T_i.translation() - T_i.rotation() * edge.T_from_to.translation();
    total += w.kappa * rotation + w.tau * translation.squaredNorm();
  }
  return total;
}

}  // namespace cairn::mapping
