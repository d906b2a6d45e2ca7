#pragma once

// The scaled unscented transform (van der Merwe): 2n + 1 sigma points of N(mean, cov)
// through a nonlinear function, with angle components averaged on the circle.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"

namespace cairn::fusion {

struct SigmaPointOptions {
  double alpha = 1.0;  // spread of the points around the mean
  double beta = 2.0;   // prior knowledge of the distribution (2 is optimal for Gaussians)
  double kappa = 0.0;  // secondary scaling
  template <class V> void visit(V& v) {
    v("alpha", alpha, options::Range(1e-4, 1.0));
    v("beta", beta, options::Range(0.0, 10.0));
    v("kappa", kappa, options::Range(0.0, 10.0));
  }
};

struct SigmaPoints {
  Eigen::MatrixXd points;  // one point per column
  Eigen::VectorXd mean_weights;
  Eigen::VectorXd covariance_weights;
};

SigmaPoints sigmaPoints(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const SigmaPointOptions& options,
                        const std::vector<int>& angle_indices);
// Weighted mean of the columns; angle rows use the circular mean.
Eigen::VectorXd weightedMean(const Eigen::MatrixXd& points, const Eigen::VectorXd& weights,
                             const std::vector<int>& angle_indices);
// Columns minus the mean, angle rows wrapped.
Eigen::MatrixXd deviations(const Eigen::MatrixXd& points, const Eigen::VectorXd& mean,
                           const std::vector<int>& angle_indices);

struct UnscentedEstimate {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;  // of the outputs
  Eigen::MatrixXd cross;       // input-output cross-covariance
};

using VectorFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

UnscentedEstimate unscentedTransform(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const VectorFunction& f,
                                     const SigmaPointOptions& options, const std::vector<int>& input_angles,
                                     const std::vector<int>& output_angles);

}  // namespace cairn::fusion
