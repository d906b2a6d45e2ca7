#include "mapping/sparse_pose_adjustment.h"

#include <sstream>

#include <ceres/ceres.h>
#include <Eigen/Cholesky>

#include "mapping/relative_pose_cost.h"

namespace cairn::mapping {

std::string SpaSummary::oneLine() const {
  std::ostringstream out;
  out << "cost " << initial_cost << " -> " << final_cost << ", " << iterations << " iterations, " << time_s * 1e3
      << " ms, " << termination;
  return out.str();
}

Eigen::Matrix3d weightsToSqrtInformation(double translation_weight, double rotation_weight) {
  return Eigen::Vector3d(translation_weight, translation_weight, rotation_weight).asDiagonal();
}

Eigen::Matrix3d sqrtInformation(const Eigen::Matrix3d& information) {
  const Eigen::LLT<Eigen::Matrix3d> llt(information);
  return llt.matrixU();
}

SpaSummary solveSpa(const SpaOptions& options, const std::vector<SpaConstraint>& constraints,
                    const std::vector<int>& fixed, std::vector<Pose2>* poses) {
  return solvePoses(
      options,
      [&](ceres::Problem* problem, const std::vector<double*>& blocks) {
        for (const auto& constraint : constraints) {
          ceres::LossFunction* loss = constraint.robust ? new ceres::HuberLoss(options.huber_scale) : nullptr;
          problem->AddResidualBlock(new RelativePoseCost(constraint.T_i_j, constraint.sqrt_information), loss,
                                    blocks[constraint.i], blocks[constraint.j]);
        }
      },
      fixed, poses);
}

SpaSummary solvePoses(const SpaOptions& options, const ResidualAdder& add, const std::vector<int>& fixed,
                      std::vector<Pose2>* poses) {
  SpaSummary result;
  std::vector<Eigen::Vector3d> values(poses->size());
  std::vector<double*> blocks(poses->size());
  for (size_t k = 0; k < poses->size(); ++k) {
    values[k] = (*poses)[k].vector();
    blocks[k] = values[k].data();
  }
  ceres::Problem problem;
  add(&problem, blocks);
  for (int k : fixed) {
    if (problem.HasParameterBlock(blocks[k])) problem.SetParameterBlockConstant(blocks[k]);
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = options.max_num_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.num_threads = options.num_threads;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  if (problem.NumResidualBlocks() > 0) ceres::Solve(solver_options, &problem, &summary);
  result.usable = summary.IsSolutionUsable();
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.time_s = summary.total_time_in_seconds;
  result.termination = problem.NumResidualBlocks() > 0 ? ceres::TerminationTypeToString(summary.termination_type)
                                                       : "no constraints";
  if (!result.usable) return result;
  for (size_t k = 0; k < poses->size(); ++k) (*poses)[k] = Pose2(values[k].x(), values[k].y(), values[k].z());
  return result;
}

}  // namespace cairn::mapping
