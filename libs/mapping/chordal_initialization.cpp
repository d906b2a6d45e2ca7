#include "mapping/chordal_initialization.h"

#include <cmath>
#include <unordered_map>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "mapping/sesync_objective.h"

namespace cairn::mapping {
namespace {

// Weighted linear least squares over 2-vectors x_1..x_{n-1} (x_0 fixed to `anchor`), one
// residual block sqrt(w) (x_j - M x_i - b) per row; solves the normal equations.
class BlockLeastSquares {
 public:
  BlockLeastSquares(int num_vertices, const Eigen::Vector2d& anchor)
      : n_(num_vertices), anchor_(anchor), rhs_(Eigen::VectorXd::Zero(2 * (num_vertices - 1))) {}

  void add(int i, int j, const Eigen::Matrix2d& M, const Eigen::Vector2d& b, double w) {
    // Residual r = x_j - M x_i - b = A_j x_j + A_i x_i - b.
    const Eigen::Matrix2d A_i = -M;
    const Eigen::Matrix2d A_j = Eigen::Matrix2d::Identity();
    Eigen::Vector2d known = b;
    if (i == 0) known -= A_i * anchor_;
    if (j == 0) known -= A_j * anchor_;
    addBlock(i, i, w * A_i.transpose() * A_i);
    addBlock(j, j, w * A_j.transpose() * A_j);
    addBlock(i, j, w * A_i.transpose() * A_j);
    addBlock(j, i, w * A_j.transpose() * A_i);
    if (i > 0) rhs_.segment<2>(2 * (i - 1)) += w * A_i.transpose() * known;
    if (j > 0) rhs_.segment<2>(2 * (j - 1)) += w * A_j.transpose() * known;
  }

  bool solve(std::vector<Eigen::Vector2d>* x) const {
    Eigen::SparseMatrix<double> H(2 * (n_ - 1), 2 * (n_ - 1));
    H.setFromTriplets(triplets_.begin(), triplets_.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::VectorXd solution = solver.solve(rhs_);
    if (solver.info() != Eigen::Success || !solution.allFinite()) return false;
    x->assign(n_, anchor_);
    for (int k = 1; k < n_; ++k) (*x)[k] = solution.segment<2>(2 * (k - 1));
    return true;
  }

 private:
  void addBlock(int row, int column, const Eigen::Matrix2d& block) {
    if (row == 0 || column == 0) return;
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) triplets_.emplace_back(2 * (row - 1) + r, 2 * (column - 1) + c, block(r, c));
    }
  }

  int n_;
  Eigen::Vector2d anchor_;
  Eigen::VectorXd rhs_;
  std::vector<Eigen::Triplet<double>> triplets_;
};

}  // namespace

bool chordalInitialization(Graph2d* graph) {
  const int n = static_cast<int>(graph->vertices.size());
  if (n < 2) return true;
  std::unordered_map<int64_t, int> index;
  for (int k = 0; k < n; ++k) index.emplace(graph->vertices[k].id, k);
  const Pose2 anchor = graph->vertices[0].pose;

  BlockLeastSquares rotations(n, Eigen::Vector2d(std::cos(anchor.yaw()), std::sin(anchor.yaw())));
  for (const auto& edge : graph->edges) {
    // (cos, sin) of R_i R_ij is R_ij acting on (cos_i, sin_i).
    rotations.add(index.at(edge.from), index.at(edge.to), edge.T_from_to.rotation(), Eigen::Vector2d::Zero(),
                  seSyncWeights(edge.information).kappa);
  }
  std::vector<Eigen::Vector2d> cos_sin;
  if (!rotations.solve(&cos_sin)) return false;
  std::vector<double> yaw(n);
  for (int k = 0; k < n; ++k) yaw[k] = std::atan2(cos_sin[k].y(), cos_sin[k].x());

  BlockLeastSquares translations(n, anchor.translation());
  for (const auto& edge : graph->edges) {
    const int i = index.at(edge.from);
    const Eigen::Vector2d b = Pose2(0.0, 0.0, yaw[i]).rotation() * edge.T_from_to.translation();
    translations.add(i, index.at(edge.to), Eigen::Matrix2d::Identity(), b, seSyncWeights(edge.information).tau);
  }
  std::vector<Eigen::Vector2d> t;
  if (!translations.solve(&t)) return false;
  for (int k = 0; k < n; ++k) graph->vertices[k].pose = Pose2(t[k], yaw[k]);
  return true;
}

}  // namespace cairn::mapping
