#pragma once

#include <Eigen/Core>

namespace cairn::testing {

// Central-difference Jacobian of f: R^N -> R^M at x, for checking analytic Jacobians.
template <int M, int N, class F>
Eigen::Matrix<double, M, N> numericalJacobian(const F& f, const Eigen::Matrix<double, N, 1>& x, double h = 1e-6) {
  Eigen::Matrix<double, M, N> J;
  for (int i = 0; i < N; ++i) {
    Eigen::Matrix<double, N, 1> dx = Eigen::Matrix<double, N, 1>::Zero();
    dx(i) = h;
    J.col(i) = (f(x + dx) - f(x - dx)) / (2.0 * h);
  }
  return J;
}

}  // namespace cairn::testing
