#include "mapping/pose_graph_2d.h"

#include <random>

#include "core/angles.h"
#include "mapping/chordal_initialization.h"
#include "mapping/sesync_objective.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

// A two-lap spiral-free circuit: 60 poses on a 10 m circle, odometry edges and loop
// closures between laps, measurements with noise; vertices hold drifting odometry.
struct CircleGraph {
  std::vector<Pose2> truth;
  Graph2d graph;

  explicit CircleGraph(double noise_sigma) {
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, noise_sigma);
    for (int k = 0; k < 60; ++k) {
      const double a = 2.0 * kPi * k / 30.0;
      truth.push_back(Pose2(5.0 * std::sin(a), 5.0 - 5.0 * std::cos(a), a));
    }
    Eigen::Matrix3d information = Eigen::Vector3d(100.0, 100.0, 400.0).asDiagonal();
    auto measure = [&](int i, int j) {
      return GraphEdge{i, j, truth[i].between(truth[j]) * Pose2(noise(rng), noise(rng), noise(rng)), information};
    };
    for (int k = 0; k + 1 < 60; ++k) graph.edges.push_back(measure(k, k + 1));
    for (int k = 0; k < 30; k += 3) graph.edges.push_back(measure(k + 30, k));
    graph.vertices.push_back({0, truth[0]});
    for (int k = 1; k < 60; ++k) {
      graph.vertices.push_back({k, graph.vertices.back().pose * graph.edges[k - 1].T_from_to * Pose2(0.0, 0.0, 0.02)});
    }
  }

  GraphOptimizationResult optimize(const std::string& initialization, const std::string& cost) {
    GraphOptimizationOptions options;
    options.initialization = initialization;
    options.cost = cost;
    return optimizeGraph(options, &graph);
  }

  double maxError() const {
    double worst = 0.0;
    for (int k = 0; k < 60; ++k) {
      worst = std::max(worst, (graph.vertices[k].pose.translation() - truth[k].translation()).norm());
    }
    return worst;
  }
};

}  // namespace

TEST_CASE("SE-Sync objective is zero on a consistent graph and matches a hand computation") {
  Graph2d graph;
  graph.vertices = {{0, Pose2()}, {1, Pose2(1.0, 0.0, 0.0)}};
  Eigen::Matrix3d information;
  information << 4, 0, 0, 0, 4, 0, 0, 0, 9;
  graph.edges = {{0, 1, Pose2(1.0, 0.0, 0.0), information}};
  CHECK(seSyncObjective(graph) == Approx(0.0).margin(1e-12));
  const IsotropicWeights w = seSyncWeights(information);
  CHECK(w.kappa == 9.0);
  CHECK(w.tau == Approx(4.0));  // 2 / trace(diag(1/4, 1/4))
  graph.vertices[1].pose = Pose2(1.0, 0.5, 0.1);
  // tau * 0.25 + kappa * 4 (1 - cos 0.1)
  CHECK(seSyncObjective(graph) == Approx(4.0 * 0.25 + 9.0 * 4.0 * (1.0 - std::cos(0.1))));
}

TEST_CASE("pose-graph optimisation of a noisy loop reduces the SE-Sync objective and the error") {
  CircleGraph circle(0.01);
  const double error_before = circle.maxError();
  const GraphOptimizationResult result = optimizeGraph(GraphOptimizationOptions{}, &circle.graph);
  REQUIRE(result.ok);
  CHECK(result.sesync_objective_final < 0.1 * result.sesync_objective_initial);
  CHECK(error_before > 1.0);
  CHECK(circle.maxError() < 0.1);
  CHECK(result.summary.iterations > 1);
}

TEST_CASE("chordal initialisation recovers a noise-free graph from a blank guess") {
  CircleGraph circle(0.0);
  for (auto& vertex : circle.graph.vertices) vertex.pose = Pose2();
  REQUIRE(chordalInitialization(&circle.graph));
  CHECK(circle.maxError() < 1e-6);
  CHECK(seSyncObjective(circle.graph) < 1e-9);
}

TEST_CASE("chordal initialisation reaches the same optimum as a good guess") {
  CircleGraph from_truth(0.01);
  for (int k = 0; k < 60; ++k) from_truth.graph.vertices[k].pose = from_truth.truth[k];
  CircleGraph from_chordal(0.01);
  const auto a = from_truth.optimize("given", "g2o");
  const auto b = from_chordal.optimize("chordal", "g2o");
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  CHECK(b.sesync_objective_final == Approx(a.sesync_objective_final).epsilon(1e-4));
}

TEST_CASE("minimising the SE-Sync cost reaches a lower SE-Sync objective than g2o's cost") {
  CircleGraph g2o_cost(0.02);
  CircleGraph sesync_cost(0.02);
  const auto a = g2o_cost.optimize("given", "g2o");
  const auto b = sesync_cost.optimize("given", "sesync");
  REQUIRE(b.ok);
  CHECK(b.sesync_objective_final <= a.sesync_objective_final);
  // Ceres' cost is half the objective.
  CHECK(b.summary.final_cost == Approx(0.5 * b.sesync_objective_final).epsilon(1e-6));
}

TEST_CASE("spanning-tree initialisation fills vertices that only edges name") {
  Graph2d graph;
  graph.edges = {{0, 1, Pose2(1.0, 0.0, kPi / 2), Eigen::Matrix3d::Identity()},
                 {2, 1, Pose2(0.0, -1.0, 0.0), Eigen::Matrix3d::Identity()}};
  REQUIRE(spanningTreeInitialization(&graph, false));
  REQUIRE(graph.vertices.size() == 3);
  CHECK(graph.vertices[1].pose.isApprox(Pose2(1.0, 0.0, kPi / 2)));
  CHECK(graph.vertices[2].pose.isApprox(Pose2(1.0, 0.0, kPi / 2) * Pose2(0.0, -1.0, 0.0).inverse()));
}

TEST_CASE("a disconnected graph is reported, not optimised") {
  Graph2d graph;
  graph.vertices = {{0, Pose2()}, {1, Pose2()}, {2, Pose2()}};
  graph.edges = {{0, 1, Pose2(1.0, 0.0, 0.0), Eigen::Matrix3d::Identity()}};
  const GraphOptimizationResult result = optimizeGraph(GraphOptimizationOptions{}, &graph);
  CHECK_FALSE(result.ok);
  CHECK(result.error == "graph is not connected to its first vertex");
}

}  // namespace cairn::mapping
