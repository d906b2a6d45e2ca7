#include "fusion/unscented_transform.h"

#include <cmath>

#include "core/angles.h"
#include "fusion/covariance.h"
#include "fusion/models.h"

namespace cairn::fusion {

SigmaPoints sigmaPoints(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const SigmaPointOptions& options,
                        const std::vector<int>& angle_indices) {
  const int n = static_cast<int>(mean.size());
  const double lambda = options.alpha * options.alpha * (n + options.kappa) - n;
  const Eigen::MatrixXd L = robustCholesky((n + lambda) * cov);
  SigmaPoints sigma;
  sigma.points.resize(n, 2 * n + 1);
  sigma.points.col(0) = mean;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd plus = mean + L.col(i), minus = mean - L.col(i);
    wrapAngles(plus, angle_indices);
    wrapAngles(minus, angle_indices);
    sigma.points.col(1 + i) = plus;
    sigma.points.col(1 + n + i) = minus;
  }
  sigma.mean_weights = Eigen::VectorXd::Constant(2 * n + 1, 0.5 / (n + lambda));
  sigma.covariance_weights = sigma.mean_weights;
  sigma.mean_weights(0) = lambda / (n + lambda);
  sigma.covariance_weights(0) = sigma.mean_weights(0) + 1.0 - options.alpha * options.alpha + options.beta;
  return sigma;
}

Eigen::VectorXd weightedMean(const Eigen::MatrixXd& points, const Eigen::VectorXd& weights,
                             const std::vector<int>& angle_indices) {
  Eigen::VectorXd mean = points * weights;
  for (int i : angle_indices) {
    const double s = points.row(i).array().sin().matrix().dot(weights);
    const double c = points.row(i).array().cos().matrix().dot(weights);
    mean(i) = std::atan2(s, c);
  }
  return mean;
}

Eigen::MatrixXd deviations(const Eigen::MatrixXd& points, const Eigen::VectorXd& mean,
                           const std::vector<int>& angle_indices) {
  Eigen::MatrixXd d = points.colwise() - mean;
  for (int i : angle_indices) d.row(i) = d.row(i).unaryExpr([](double a) { return wrapAngle(a); });
  return d;
}

UnscentedEstimate unscentedTransform(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const VectorFunction& f,
                                     const SigmaPointOptions& options, const std::vector<int>& input_angles,
                                     const std::vector<int>& output_angles) {
  const SigmaPoints sigma = sigmaPoints(mean, cov, options, input_angles);
  const Eigen::VectorXd first = f(sigma.points.col(0));
  Eigen::MatrixXd outputs(first.size(), sigma.points.cols());
  outputs.col(0) = first;
  for (int i = 1; i < sigma.points.cols(); ++i) outputs.col(i) = f(sigma.points.col(i));
  UnscentedEstimate estimate;
  estimate.mean = weightedMean(outputs, sigma.mean_weights, output_angles);
  const Eigen::MatrixXd dy = deviations(outputs, estimate.mean, output_angles);
  const Eigen::MatrixXd dx = deviations(sigma.points, mean, input_angles);
  estimate.covariance = symmetrised(dy * sigma.covariance_weights.asDiagonal() * dy.transpose());
  estimate.cross = dx * sigma.covariance_weights.asDiagonal() * dy.transpose();
  return estimate;
}

}  // namespace cairn::fusion
