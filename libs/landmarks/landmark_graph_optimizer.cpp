#include "landmarks/landmark_graph_optimizer.h"

#include <unordered_map>

#include <ceres/ceres.h>
#include <Eigen/Cholesky>

#include "mapping/pose_graph_2d.h"
#include "mapping/relative_pose_cost.h"

namespace cairn::landmarks {
namespace {

struct LandmarkEdgeCost {
  LandmarkEdgeCost(const Eigen::Vector2d& z, const Eigen::Matrix2d& sqrt_information)
      : z_(z), sqrt_information_(sqrt_information) {}
  template <class T> bool operator()(const T* pose, const T* landmark, T* residual) const {
    using std::cos;
    using std::sin;
    const T dx = landmark[0] - pose[0], dy = landmark[1] - pose[1];
    const T c = cos(pose[2]), s = sin(pose[2]);
    const T ex = c * dx + s * dy - z_.x();
    const T ey = -s * dx + c * dy - z_.y();
    residual[0] = sqrt_information_(0, 0) * ex + sqrt_information_(0, 1) * ey;
    residual[1] = sqrt_information_(1, 0) * ex + sqrt_information_(1, 1) * ey;
    return true;
  }
  Eigen::Vector2d z_;
  Eigen::Matrix2d sqrt_information_;
};

Eigen::Matrix2d sqrtInformation2(const Eigen::Matrix2d& information) {
  const Eigen::LLT<Eigen::Matrix2d> llt(information);
  return llt.matrixU();
}

// Poses: the file's, else composed along the odometry from the first pose.
bool initializePoses(io::LandmarkGraph* graph) {
  mapping::Graph2d poses;
  for (const auto& [id, pose] : graph->poses.vertices) poses.vertices.push_back({id, pose});
  for (const auto& e : graph->poses.edges) poses.edges.push_back({e.from, e.to, e.T_from_to, e.information});
  if (poses.vertices.empty() && !poses.edges.empty()) poses.vertices.push_back({poses.edges.front().from, Pose2()});
  if (!mapping::spanningTreeInitialization(&poses, true)) return false;
  for (const auto& v : poses.vertices) graph->poses.vertices[v.id] = v.pose;
  return true;
}

double chi2(const io::LandmarkGraph& graph) {
  double sum = 0.0;
  for (const auto& e : graph.poses.edges) {
    const Eigen::Vector3d r =
        mapping::sqrtInformation(e.information) *
        mapping::RelativePoseCost::error(e.T_from_to, graph.poses.vertices.at(e.from).vector(),
                                         graph.poses.vertices.at(e.to).vector());
    sum += r.squaredNorm();
  }
  for (const auto& e : graph.landmark_edges) {
    const Eigen::Vector2d r = sqrtInformation2(e.information) *
        (graph.poses.vertices.at(e.pose).inverse() * graph.landmarks.at(e.landmark) - e.p_pose_landmark);
    sum += r.squaredNorm();
  }
  return sum;
}

}  // namespace

LandmarkGraphResult optimizeLandmarkGraph(const LandmarkGraphOptions& options, io::LandmarkGraph* graph) {
  LandmarkGraphResult result;
  if (graph->poses.edges.empty() && graph->landmark_edges.empty()) {
    result.error = "empty graph";
    return result;
  }
  if (!initializePoses(graph)) {
    result.error = "the poses are not connected by odometry to the first pose";
    return result;
  }
  for (const auto& e : graph->landmark_edges) {
    if (graph->poses.vertices.count(e.landmark) || graph->landmarks.count(e.pose)) {
      result.error = "id " + std::to_string(e.landmark) + " names both a pose and a landmark";
      return result;
    }
  }
  for (const auto& e : graph->landmark_edges) {
    const auto pose = graph->poses.vertices.find(e.pose);
    if (pose == graph->poses.vertices.end()) {
      result.error = "landmark edge from pose " + std::to_string(e.pose) + ", which no odometry edge names";
      return result;
    }
    graph->landmarks.emplace(e.landmark, pose->second * e.p_pose_landmark);
  }
  result.chi2_initial = chi2(*graph);

  // Parameter blocks in id order; the first pose (the smallest id) stays fixed.
  std::vector<int64_t> pose_ids;
  std::vector<Pose2> poses;
  std::unordered_map<int64_t, int> pose_index;
  for (const auto& [id, pose] : graph->poses.vertices) {
    pose_index[id] = static_cast<int>(poses.size());
    pose_ids.push_back(id);
    poses.push_back(pose);
  }
  std::unordered_map<int64_t, Eigen::Vector2d> landmarks(graph->landmarks.begin(), graph->landmarks.end());
  const auto add = [&](ceres::Problem* problem, const std::vector<double*>& blocks) {
    for (const auto& e : graph->poses.edges) {
      problem->AddResidualBlock(new mapping::RelativePoseCost(e.T_from_to, mapping::sqrtInformation(e.information)),
                                nullptr, blocks[pose_index.at(e.from)], blocks[pose_index.at(e.to)]);
    }
    for (const auto& e : graph->landmark_edges) {
      auto* cost = new ceres::AutoDiffCostFunction<LandmarkEdgeCost, 2, 3, 2>(
          new LandmarkEdgeCost(e.p_pose_landmark, sqrtInformation2(e.information)));
      ceres::LossFunction* loss = options.robust ? new ceres::HuberLoss(options.solver.huber_scale) : nullptr;
      problem->AddResidualBlock(cost, loss, blocks[pose_index.at(e.pose)], landmarks.at(e.landmark).data());
    }
  };
  result.summary = mapping::solvePoses(options.solver, add, {0}, &poses);
  result.ok = result.summary.usable;
  if (!result.ok) {
    result.error = "solver: " + result.summary.termination;
    return result;
  }
  for (size_t k = 0; k < poses.size(); ++k) graph->poses.vertices[pose_ids[k]] = poses[k];
  for (const auto& [id, p] : landmarks) graph->landmarks[id] = p;
  result.chi2_final = chi2(*graph);
  result.num_poses = static_cast<int>(poses.size());
  result.num_landmarks = static_cast<int>(landmarks.size());
  return result;
}

}  // namespace cairn::landmarks
