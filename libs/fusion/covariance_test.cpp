#include "fusion/covariance.h"

#include <cmath>

#include "testing/catch.h"

namespace cairn::fusion {

TEST_CASE("positive semi-definiteness is checked, not assumed") {
  Eigen::Matrix2d m;
  m << 1.0, 0.0, 0.0, 0.0;
  CHECK(isPositiveSemiDefinite(m));
  m << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and -1
  CHECK_FALSE(isPositiveSemiDefinite(m));
  m << 1.0, 0.5, 0.0, 1.0;  // not symmetric
  CHECK_FALSE(isPositiveSemiDefinite(m));
  m << 1.0, 0.0, 0.0, NAN;
  CHECK_FALSE(isPositiveSemiDefinite(m));
}

TEST_CASE("clamping relative to a nominal covariance bounds every direction") {
  const Eigen::Matrix2d nominal = Eigen::Vector2d(1e-4, 1.0).asDiagonal();
  Eigen::Matrix2d wild;
  wild << -5.0, 0.0, 0.0, 1e6;
  const Eigen::MatrixXd clamped = clampRelativeTo(wild, nominal, 0.1, 10.0);
  CHECK(clamped(0, 0) == Approx(1e-5));
  CHECK(clamped(1, 1) == Approx(10.0));
  CHECK(isPositiveSemiDefinite(clamped));
}

TEST_CASE("the Cholesky factor survives a matrix made slightly indefinite by round-off") {
  Eigen::Matrix2d m;
  m << 1.0, 1.0, 1.0, 1.0 - 1e-15;
  const Eigen::MatrixXd L = robustCholesky(m);
  CHECK(L.allFinite());
  CHECK((L * L.transpose() - m).cwiseAbs().maxCoeff() < 1e-9);
}

}  // namespace cairn::fusion
