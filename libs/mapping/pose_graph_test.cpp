#include "mapping/pose_graph.h"

#include <map>

#include "core/angles.h"
#include "mapping/graph_slam.h"
#include "mapping/map_state.h"
#include "mapping/testing_world.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

struct Run {
  std::vector<ScanResult> results;
  std::vector<int> nodes_before;  // nodes inserted before each scan
  std::vector<int> optimizations_seen;  // status().num_optimizations after each scan
  std::vector<TrajectoryPoint> trajectory;
};

// The loop world with 2% odometry scale error; the back end inline, lagged or in the background.
Run drive(bool run_in_background, int lag_nodes) {
  GraphSlamOptions options = testing::loopWorldSlamOptions(run_in_background);
  options.pose_graph.deterministic_lag_nodes = lag_nodes;
  GraphSlam slam(options);
  const testing::LoopDrive loop(0.3, false);
  Run run;
  for (size_t k = 0; k < loop.truth.size(); ++k) {
    const Utime utime = testing::LoopDrive::stamp(k);
    slam.addOdometry(utime, loop.odometry[k]);
    run.nodes_before.push_back(slam.status().num_nodes);
    run.results.push_back(slam.addScan(utime, loop.scans[k]));
    run.optimizations_seen.push_back(slam.status().num_optimizations);
  }
  slam.finish();
  run.trajectory = slam.trajectory();
  return run;
}

}  // namespace

TEST_CASE("lagged back end: inline results, exactly lag nodes late") {
  const int lag = 15;
  const Run inline_run = drive(false, 0);
  const Run lagged = drive(false, lag);
  REQUIRE(inline_run.results.size() == lagged.results.size());
  // The correction inline showed with n nodes inserted.
  std::map<int, Pose2> correction;
  for (size_t k = 0; k < inline_run.results.size(); ++k) {
    const ScanResult& r = inline_run.results[k];
    correction.emplace(inline_run.nodes_before[k], r.T_map_base * r.T_local_base.inverse());
  }
  int num_differing = 0;
  for (size_t k = 0; k < lagged.results.size(); ++k) {
    const ScanResult& r = lagged.results[k];
    // Local SLAM does not depend on the back end.
    REQUIRE(r.T_local_base.isApprox(inline_run.results[k].T_local_base, 1e-12));
    const int seen = std::max(0, lagged.nodes_before[k] - lag);
    REQUIRE(correction.count(seen) == 1);
    CHECK((r.T_map_base * r.T_local_base.inverse()).isApprox(correction.at(seen), 1e-12));
    num_differing += r.T_map_base.isApprox(inline_run.results[k].T_map_base, 1e-9) ? 0 : 1;
  }
  CHECK(num_differing > 0);  // the lag shows
  CHECK(inline_run.optimizations_seen.back() >= 2);
  // The final optimisation waits for everything: the same trajectory as inline and in the background.
  const Run background = drive(true, lag);
  for (const Run* other : {&lagged, &background}) {
    REQUIRE(other->trajectory.size() == inline_run.trajectory.size());
    for (size_t n = 0; n < inline_run.trajectory.size(); ++n) {
      CHECK(other->trajectory[n].T_map_base.isApprox(inline_run.trajectory[n].T_map_base, 1e-12));
    }
  }
}

namespace {

// The whole loop mapped inline with every loop closure kept, then only the right ones (within
// 0.2 m and 2 deg of the truth through the submap's first node) that the optimised graph agrees
// with left in it. (Four closures to submap 0 here are wrong by 0.6-1.8 m along a corridor and
// agree with each other: the optimised graph follows them and stays 1.8 m from the three right
// ones to that submap, so the residual test would drop the right ones and keep three wrong.)
const PoseGraphState& loopGraph() {
  static const PoseGraphState state = [] {
    GraphSlamOptions options = testing::loopWorldSlamOptions(false);
    options.pose_graph.max_loop_closure_residual_m = 0.0;
    GraphSlam slam(options);
    const testing::LoopDrive loop(0.3, false);
    const std::vector<Pose2>& truth = loop.truth;
    for (size_t k = 0; k < truth.size(); ++k) {
      slam.addOdometry(testing::LoopDrive::stamp(k), loop.odometry[k]);
      slam.addScan(testing::LoopDrive::stamp(k), loop.scans[k]);
    }
    slam.finish();
    PoseGraphState graph = slam.captureState().pose_graph;
    const auto truthAt = [&](int node) {
      return truth[static_cast<size_t>((graph.nodes[static_cast<size_t>(node)].utime - 1'000'000) / 100'000)];
    };
    std::map<int, ConstraintData> anchor;  // each submap's first node
    for (const ConstraintData& c : graph.constraints) {
      if (!c.loop_closure && (anchor.count(c.submap) == 0 || c.node < anchor[c.submap].node)) anchor[c.submap] = c;
    }
    std::vector<ConstraintData> kept;
    for (const ConstraintData& c : graph.constraints) {
      const ConstraintData& a = anchor.at(c.submap);
      const Pose2 error = a.T_submap_node.between(c.T_submap_node).between(truthAt(a.node).between(truthAt(c.node)));
      const Pose2 optimized = graph.submaps[static_cast<size_t>(c.submap)].T_global_submap.between(
          graph.nodes[static_cast<size_t>(c.node)].T_global_node);
      const bool right = error.translation().norm() < 0.2 && std::abs(error.yaw()) < degToRad(2.0);
      const bool agreed = c.T_submap_node.between(optimized).translation().norm() < 0.2;
      if (!c.loop_closure || (right && agreed)) kept.push_back(c);
    }
    graph.constraints = std::move(kept);
    return graph;
  }();
  return state;
}

bool sameConstraint(const ConstraintData& a, const ConstraintData& b) {
  return a.submap == b.submap && a.node == b.node && a.loop_closure == b.loop_closure &&
         a.T_submap_node.vector() == b.T_submap_node.vector();
}

int count(const std::vector<ConstraintData>& constraints, const ConstraintData& c) {
  int n = 0;
  for (const ConstraintData& other : constraints) n += sameConstraint(other, c) ? 1 : 0;
  return n;
}

struct Optimized {
  PoseGraphState state;
  std::shared_ptr<const PoseGraphSnapshot> snapshot;
};

Optimized optimizeGraph(const PoseGraphState& graph, double max_loop_closure_residual_m) {
  PoseGraphOptions options = testing::loopWorldSlamOptions(false).pose_graph;
  options.deterministic_lag_nodes = 0;
  options.max_loop_closure_residual_m = max_loop_closure_residual_m;
  // Without the scan-to-scan rotations, which stiffen the chain of nodes so much that the
  // wrong closure's pull (what this measures) is only about 2 mm.
  options.scan_to_scan_rotation_weight = 0.0;
  PoseGraph pose_graph(options, graph, {});
  pose_graph.runFinalOptimization();
  return {pose_graph.captureState(), pose_graph.snapshot()};
}

}  // namespace

TEST_CASE("a loop closure the optimised graph disagrees with is dropped, the right ones kept") {
  const PoseGraphState& right = loopGraph();
  std::vector<ConstraintData> closures;
  for (const ConstraintData& c : right.constraints) {
    if (c.loop_closure) closures.push_back(c);
  }
  REQUIRE(closures.size() >= 4);
  // One closure again, its node's pose in the submap shifted by 3 m.
  ConstraintData wrong = closures[closures.size() / 2];
  wrong.T_submap_node = Pose2(wrong.T_submap_node.x() + 3.0, wrong.T_submap_node.y(), wrong.T_submap_node.yaw());
  PoseGraphState with_wrong = right;
  with_wrong.constraints.push_back(wrong);

  const Optimized pruned = optimizeGraph(with_wrong, 0.5);
  CHECK(count(pruned.state.constraints, wrong) == 0);
  for (const ConstraintData& c : right.constraints) CHECK(count(pruned.state.constraints, c) == 1);
  CHECK(pruned.state.constraints.size() == right.constraints.size());
  CHECK(pruned.state.num_loop_closures_dropped == 1);
  CHECK(pruned.snapshot->num_loop_closures_dropped == 1);
  CHECK(pruned.snapshot->num_loop_closures == static_cast<int>(closures.size()));
  CHECK(pruned.snapshot->num_constraints == static_cast<int>(right.constraints.size()));

  // Solved again without it: the poses are those of the graph that never had it, not pulled
  // towards the wrong closure as after the first, robust, solve.
  const Optimized never = optimizeGraph(right, 0.5);
  const Optimized kept = optimizeGraph(with_wrong, 0.0);
  REQUIRE(never.state.num_loop_closures_dropped == 0);
  double pruned_error_m = 0.0, kept_error_m = 0.0;
  for (size_t n = 0; n < right.nodes.size(); ++n) {
    const Eigen::Vector2d reference = never.state.nodes[n].T_global_node.translation();
    pruned_error_m = std::max(pruned_error_m, (pruned.state.nodes[n].T_global_node.translation() - reference).norm());
    kept_error_m = std::max(kept_error_m, (kept.state.nodes[n].T_global_node.translation() - reference).norm());
  }
  CAPTURE(pruned_error_m, kept_error_m);
  CHECK(pruned_error_m < 1e-3);
  CHECK(kept_error_m > 10 * pruned_error_m);

  // With the option at 0 the wrong closure stays in the graph.
  CHECK(count(kept.state.constraints, wrong) == 1);
  CHECK(kept.state.constraints.size() == right.constraints.size() + 1);
  CHECK(kept.state.num_loop_closures_dropped == 0);
  CHECK(kept.snapshot->num_loop_closures == static_cast<int>(closures.size()) + 1);
}

TEST_CASE("a dropped loop closure stays dropped and is counted through save and load") {
  const PoseGraphState& right = loopGraph();
  PoseGraphState with_wrong = right;
  for (const ConstraintData& c : right.constraints) {
    if (!c.loop_closure) continue;
    ConstraintData wrong = c;
    wrong.T_submap_node = Pose2(c.T_submap_node.x(), c.T_submap_node.y() - 3.0, c.T_submap_node.yaw());
    with_wrong.constraints.push_back(wrong);
    break;
  }
  const Optimized first = optimizeGraph(with_wrong, 0.5);
  REQUIRE(first.state.num_loop_closures_dropped == 1);
  // Optimised again from the saved graph: nothing comes back, the count is kept.
  const Optimized again = optimizeGraph(first.state, 0.5);
  CHECK(again.state.num_loop_closures_dropped == 1);
  CHECK(again.state.constraints.size() == right.constraints.size());
  CHECK(again.snapshot->num_loop_closures_dropped == 1);
}

}  // namespace cairn::mapping
