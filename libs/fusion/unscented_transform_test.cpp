#include "fusion/unscented_transform.h"

#include <cmath>
#include <random>

#include "testing/catch.h"

namespace cairn::fusion {

// Polar to Cartesian with a wide bearing spread: the classic case where linearising
// gets the mean wrong and the unscented transform does not.
TEST_CASE("the unscented transform matches Monte Carlo on a nonlinear function, linearisation does not") {
  const Eigen::Vector2d mean(10.0, 0.6);  // range m, bearing rad
  Eigen::Matrix2d cov;
  cov << 0.04, 0.0, 0.0, 0.09;
  const auto toXy = [](double r, double bearing) { return Eigen::Vector2d(r * std::cos(bearing), r * std::sin(bearing)); };
  const auto polar = [&toXy](const Eigen::VectorXd& p) { return Eigen::VectorXd(toXy(p(0), p(1))); };

  std::mt19937 rng(42);
  std::normal_distribution<double> range(mean(0), 0.2), bearing(mean(1), 0.3);
  const int n = 400000;
  Eigen::Matrix2Xd samples(2, n);
  for (int i = 0; i < n; ++i) {
    const double r = range(rng);
    samples.col(i) = toXy(r, bearing(rng));
  }
  const Eigen::Vector2d mc_mean = samples.rowwise().mean();
  const Eigen::Matrix2Xd centred = samples.colwise() - mc_mean;
  const Eigen::Matrix2d mc_cov = centred * centred.transpose() / (n - 1);

  SigmaPointOptions options;
  options.kappa = 1.0;  // 3 - n: matches the Gaussian's fourth moment
  const UnscentedEstimate ut = unscentedTransform(mean, cov, polar, options, {}, {});
  const Eigen::Vector2d linearised = polar(mean);

  const double ut_error = (ut.mean - mc_mean).norm();
  const double linear_error = (linearised - mc_mean).norm();
  INFO("UT mean error " << ut_error << " m, linearised " << linear_error << " m");
  CHECK(ut_error < 0.02);  // Monte Carlo standard error is ~0.005 m
  CHECK(linear_error > 0.3);
  CHECK(((ut.covariance - mc_cov).norm() / mc_cov.norm()) < 0.05);
}

TEST_CASE("angles are averaged on the circle across the wrap") {
  Eigen::MatrixXd points(1, 2);
  points << 3.1, -3.1;
  const Eigen::VectorXd mean = weightedMean(points, Eigen::Vector2d(0.5, 0.5), {0});
  CHECK(std::abs(std::abs(mean(0)) - M_PI) < 1e-9);
  const Eigen::MatrixXd d = deviations(points, mean, {0});
  CHECK(d.cwiseAbs().maxCoeff() < 0.05);
}

}  // namespace cairn::fusion
