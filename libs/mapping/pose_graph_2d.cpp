#include "mapping/pose_graph_2d.h"

#include <deque>

#include <ceres/ceres.h>
#include <unordered_map>

#include "mapping/chordal_initialization.h"
#include "mapping/sesync_objective.h"

namespace cairn::mapping {
namespace {

// Vertex index by id, appending vertices that only edges name.
std::unordered_map<int64_t, int> indexVertices(Graph2d* graph) {
  std::unordered_map<int64_t, int> index;
  for (size_t k = 0; k < graph->vertices.size(); ++k) index.emplace(graph->vertices[k].id, static_cast<int>(k));
  for (const auto& edge : graph->edges) {
    for (int64_t id : {edge.from, edge.to}) {
      if (index.emplace(id, static_cast<int>(graph->vertices.size())).second) graph->vertices.push_back({id, Pose2()});
    }
  }
  return index;
}

}  // namespace

bool spanningTreeInitialization(Graph2d* graph, bool keep_given) {
  const size_t num_given = graph->vertices.size();
  const auto index = indexVertices(graph);
  if (graph->vertices.empty()) return true;
  std::vector<std::vector<std::pair<int, const GraphEdge*>>> adjacent(graph->vertices.size());
  for (const auto& edge : graph->edges) {
    adjacent[index.at(edge.from)].push_back({index.at(edge.to), &edge});
    adjacent[index.at(edge.to)].push_back({index.at(edge.from), &edge});
  }
  std::vector<bool> placed(graph->vertices.size(), false);
  std::deque<int> queue = {0};
  placed[0] = true;
  while (!queue.empty()) {
    const int at = queue.front();
    queue.pop_front();
    for (const auto& [next, edge] : adjacent[at]) {
      if (placed[next]) continue;
      placed[next] = true;
      queue.push_back(next);
      if (keep_given && static_cast<size_t>(next) < num_given) continue;
      const Pose2& here = graph->vertices[at].pose;
      graph->vertices[next].pose = index.at(edge->from) == at ? here * edge->T_from_to : here * edge->T_from_to.inverse();
    }
  }
  for (bool p : placed) {
    if (!p) return false;
  }
  return true;
}

GraphOptimizationResult optimizeGraph(const GraphOptimizationOptions& options, Graph2d* graph) {
  GraphOptimizationResult result;
  if (graph->vertices.empty() && graph->edges.empty()) {
    result.error = "empty graph";
    return result;
  }
  const bool connected = spanningTreeInitialization(graph, options.initialization == "given");
  if (!connected) {
    result.error = "graph is not connected to its first vertex";
    return result;
  }
  if (options.initialization == "chordal" && !chordalInitialization(graph)) {
    result.error = "chordal initialization failed (singular system)";
    return result;
  }
  const auto index = indexVertices(graph);
  std::vector<Pose2> poses;
  poses.reserve(graph->vertices.size());
  for (const auto& vertex : graph->vertices) poses.push_back(vertex.pose);
  result.sesync_objective_initial = seSyncObjective(*graph);
  if (options.cost == "sesync") {
    const auto add = [&](ceres::Problem* problem, const std::vector<double*>& blocks) {
      for (const auto& edge : graph->edges) {
        ceres::LossFunction* loss = options.robust ? new ceres::HuberLoss(options.solver.huber_scale) : nullptr;
        problem->AddResidualBlock(newSeSyncCost(edge), loss, blocks[index.at(edge.from)], blocks[index.at(edge.to)]);
      }
    };
    result.summary = solvePoses(options.solver, add, {0}, &poses);
  } else {
    std::vector<SpaConstraint> constraints;
    constraints.reserve(graph->edges.size());
    for (const auto& edge : graph->edges) {
      constraints.push_back({index.at(edge.from), index.at(edge.to), edge.T_from_to,
                             sqrtInformation(edge.information), options.robust});
    }
    result.summary = solveSpa(options.solver, constraints, {0}, &poses);
  }
  for (size_t k = 0; k < poses.size(); ++k) graph->vertices[k].pose = poses[k];
  result.sesync_objective_final = seSyncObjective(*graph);
  result.ok = result.summary.usable;
  if (!result.ok) result.error = "solver: " + result.summary.termination;
  return result;
}

}  // namespace cairn::mapping
