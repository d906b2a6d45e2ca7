#include "fusion/covariance.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace cairn::fusion {

Eigen::MatrixXd symmetrised(const Eigen::MatrixXd& m) { return 0.5 * (m + m.transpose()); }

Eigen::MatrixXd clampEigenvalues(const Eigen::MatrixXd& m, double floor, double ceiling) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetrised(m));
  const Eigen::VectorXd values = solver.eigenvalues().cwiseMax(floor).cwiseMin(ceiling);
  return symmetrised(solver.eigenvectors() * values.asDiagonal() * solver.eigenvectors().transpose());
}

Eigen::MatrixXd clampRelativeTo(const Eigen::MatrixXd& m, const Eigen::MatrixXd& nominal, double min_ratio,
                                double max_ratio) {
  const Eigen::VectorXd d = nominal.diagonal().cwiseMax(1e-12 * std::max(1e-300, nominal.diagonal().maxCoeff()));
  const Eigen::VectorXd s = d.cwiseSqrt();
  const Eigen::MatrixXd normalised = s.cwiseInverse().asDiagonal() * m * s.cwiseInverse().asDiagonal();
  return symmetrised(s.asDiagonal() * clampEigenvalues(normalised, min_ratio, max_ratio) * s.asDiagonal());
}

bool allFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

bool isPositiveSemiDefinite(const Eigen::MatrixXd& m, double tolerance) {
  if (m.rows() != m.cols() || !m.allFinite()) return false;
  const double scale = std::max(1e-300, m.cwiseAbs().maxCoeff());
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-6 * scale) return false;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(symmetrised(m), Eigen::EigenvaluesOnly);
  return solver.eigenvalues().minCoeff() >= -tolerance * scale;
}

Eigen::MatrixXd robustCholesky(const Eigen::MatrixXd& m) {
  Eigen::LLT<Eigen::MatrixXd> llt(m);
  if (llt.info() == Eigen::Success) return llt.matrixL();
  const double scale = std::max(1e-300, m.diagonal().cwiseAbs().maxCoeff());
  return Eigen::LLT<Eigen::MatrixXd>(clampEigenvalues(m, 1e-12 * scale, INFINITY)).matrixL();
}

}  // namespace cairn::fusion
