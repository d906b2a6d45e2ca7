#pragma once

// Pose-graph optimisation on public 2D graphs (g2o EDGE_SE2, TORO EDGE2 once converted), as
// plain structs: the readers live in libs/io.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.h"
#include "mapping/sparse_pose_adjustment.h"

namespace cairn::mapping {

struct GraphVertex {
  int64_t id = 0;
  Pose2 pose;
};

struct GraphEdge {
  int64_t from = 0;
  int64_t to = 0;
  Pose2 T_from_to;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // over (x, y, yaw)
};

struct Graph2d {
  std::vector<GraphVertex> vertices;  // initial guesses; vertices only edges name are added
  std::vector<GraphEdge> edges;
};

struct GraphOptimizationOptions {
  // "given": the vertex poses (vertices without one come from a spanning tree of edges);
  // "spanning_tree": compose edges outward from the first vertex (the odometry guess);
  // "chordal": chordal-relaxation rotations, then linear translations (Carlone et al. 2015).
  std::string initialization = "given";
  // "g2o": g2o's chi^2 with the full information matrices; "sesync": SE-Sync's objective
  // (chordal rotation error, isotropic weights), to compare with its published optima.
  std::string cost = "g2o";
  bool robust = false;  // Huber loss on every edge, with solver.huber_scale
  SpaOptions solver{100, 1.0, 1e-10, 1};
  template <class V> void visit(V& v) {
    v("initialization", initialization, options::OneOf{"given", "spanning_tree", "chordal"});
    v("cost", cost, options::OneOf{"g2o", "sesync"});
    v("robust", robust);
    v("solver", solver);
  }
};

struct GraphOptimizationResult {
  bool ok = false;
  std::string error;  // when not ok: what is wrong with the graph
  SpaSummary summary;
  double sesync_objective_initial = 0.0;
  double sesync_objective_final = 0.0;
};

// Optimises the graph in place; the first vertex stays fixed. Vertices are kept in their
// order, with vertices only named by edges appended.
GraphOptimizationResult optimizeGraph(const GraphOptimizationOptions& options, Graph2d* graph);

// Fills vertices (appending missing ones) by composing edges breadth-first from the first
// vertex; false if some vertex is not connected to it.
bool spanningTreeInitialization(Graph2d* graph, bool keep_given);

}  // namespace cairn::mapping
