#pragma once

// Keeping covariance matrices usable: symmetry, an eigenvalue floor, PSD checks and a
// Cholesky factor that survives round-off.

#include <Eigen/Core>

namespace cairn::fusion {

Eigen::MatrixXd symmetrised(const Eigen::MatrixXd& m);
// Symmetrises and clamps the eigenvalues into [floor, ceiling].
Eigen::MatrixXd clampEigenvalues(const Eigen::MatrixXd& m, double floor, double ceiling);
// Clamps m relative to a nominal covariance: with D = diag(nominal), the eigenvalues
// of D^-1/2 m D^-1/2 are kept in [min_ratio, max_ratio], so every direction stays
// within those factors of its nominal variance whatever the components' scales.
Eigen::MatrixXd clampRelativeTo(const Eigen::MatrixXd& m, const Eigen::MatrixXd& nominal, double min_ratio,
                                double max_ratio);
// Finite, symmetric (to a relative tolerance) and no eigenvalue below -tolerance * scale.
bool isPositiveSemiDefinite(const Eigen::MatrixXd& m, double tolerance = 1e-9);
bool allFinite(const Eigen::MatrixXd& m);
// Lower Cholesky factor of m; repairs m (eigenvalue floor) when round-off made it indefinite.
Eigen::MatrixXd robustCholesky(const Eigen::MatrixXd& m);

}  // namespace cairn::fusion
