#pragma once

// Batch optimisation of a pose graph with point landmarks (Victoria Park as iSAM gives it):
// relative-pose edges as in sparse pose adjustment, and landmark edges with the residual
//   e = S (R(theta_i)^T (l_j - t_i) - z_ij),   S^T S = information,
// solved together in Ceres with the first pose fixed. Poses the file gives no guess for are
// composed along the odometry; landmarks without a guess are placed by their first
// observation.

#include <string>

#include "core/options.h"
#include "io/landmark_graph.h"
#include "mapping/sparse_pose_adjustment.h"

namespace cairn::landmarks {

struct LandmarkGraphOptions {
  bool robust = false;  // Huber loss (solver.huber_scale) on the landmark edges
  // 2000 iterations: from dead reckoning, Victoria Park (6969 poses, 151 trees) needs 238 to
  // converge; at 100 it stopped at chi^2 1.9e7 instead of 6.5e5.
  mapping::SpaOptions solver{2000, 1.0, 1e-10, 1};
  template <class V> void visit(V& v) {
    v("robust", robust);
    v("solver", solver);
  }
};

struct LandmarkGraphResult {
  bool ok = false;
  std::string error;  // when not ok
  mapping::SpaSummary summary;
  double chi2_initial = 0.0;  // sum of squared whitened residuals, g2o's chi^2
  double chi2_final = 0.0;
  int num_poses = 0;
  int num_landmarks = 0;
};

// Optimises in place; fills in the guesses of poses and landmarks the file lacks.
LandmarkGraphResult optimizeLandmarkGraph(const LandmarkGraphOptions& options, io::LandmarkGraph* graph);

}  // namespace cairn::landmarks
