#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "core/pose2.h"

namespace ceres {
class Problem;
}

namespace cairn::mapping {

struct SpaOptions {
  int max_num_iterations = 50;
  double huber_scale = 10.0;  // on robust constraints (loop closures); Cartographer's 1e1
  double function_tolerance = 1e-6;
  int num_threads = 1;
  template <class V> void visit(V& v) {
    v("max_num_iterations", max_num_iterations, options::AtLeast(1));
    v("huber_scale", huber_scale, options::AtLeast(0.0));
    v("function_tolerance", function_tolerance, options::Range(0.0, 1.0));
    v("num_threads", num_threads, options::AtLeast(1));
  }
};

// A relative-pose measurement T_i_j between poses i and j.
struct SpaConstraint {
  int i = 0;
  int j = 0;
  Pose2 T_i_j;
  Eigen::Matrix3d sqrt_information = Eigen::Matrix3d::Identity();
  bool robust = false;  // Huber loss (loop closures)
};

// What a solve did, Ceres-style; cost is 0.5 * sum of squared weighted residuals.
struct SpaSummary {
  bool usable = false;  // Ceres reached convergence or the iteration limit with a valid solution
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  double time_s = 0.0;
  std::string termination;
  std::string oneLine() const;
};

// Square-root information for translation and rotation weights, as Cartographer uses them.
Eigen::Matrix3d weightsToSqrtInformation(double translation_weight, double rotation_weight);
// Upper-triangular square root S of an information matrix, S^T S = information.
Eigen::Matrix3d sqrtInformation(const Eigen::Matrix3d& information);

// Sparse pose adjustment (Konolige et al. 2010) with Ceres: moves the poses to minimise
// all constraints; poses whose index is in `fixed` do not move.
SpaSummary solveSpa(const SpaOptions& options, const std::vector<SpaConstraint>& constraints,
                    const std::vector<int>& fixed, std::vector<Pose2>* poses);

// The solver behind solveSpa for other residuals: `add` puts residual blocks on the
// problem over the (x, y, yaw) parameter blocks, one per pose, in pose order.
using ResidualAdder = std::function<void(ceres::Problem* problem, const std::vector<double*>& pose_blocks)>;
SpaSummary solvePoses(const SpaOptions& options, const ResidualAdder& add, const std::vector<int>& fixed,
                      std::vector<Pose2>* poses);

}  // namespace cairn::mapping
