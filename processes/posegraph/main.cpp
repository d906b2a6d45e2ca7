// cairn-posegraph: optimises a 2D pose graph file offline and writes the result as g2o.
//
//   cairn-posegraph FILE.g2o|FILE.graph [-o OUT.g2o] [--init file|odometry|chordal]
//                   [--cost sesync|g2o] [--iterations N]
//
// Prints the SE-Sync objective (Rosen et al., IJRR 2019, Problem 1) before and after, the
// solver's iterations and the time. --init file keeps the file's vertex guesses (vertices
// it lacks are composed from edges); odometry composes all of them along a spanning tree
// from the first vertex; chordal uses the chordal relaxation (Carlone et al. 2015).
// A file with bad lines (that do not parse, absurd values, an information matrix that is
// not positive definite) is refused (exit 1) with each line named, unless --skip-bad-lines.

#include <chrono>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "io/pose_graph_reader.h"
#include "io/pose_graph_writer.h"
#include "mapping/pose_graph_2d.h"

namespace {

cairn::mapping::Graph2d toGraph2d(const cairn::io::PoseGraph& file) {
  cairn::mapping::Graph2d graph;
  graph.vertices.reserve(file.vertices.size());
  for (const auto& [id, pose] : file.vertices) graph.vertices.push_back({id, pose});
  graph.edges.reserve(file.edges.size());
  for (const auto& e : file.edges) graph.edges.push_back({e.from, e.to, e.T_from_to, e.information});
  return graph;
}

cairn::io::PoseGraph toPoseGraph(const cairn::mapping::Graph2d& graph) {
  cairn::io::PoseGraph file;
  for (const auto& v : graph.vertices) file.vertices[v.id] = v.pose;
  file.edges.reserve(graph.edges.size());
  for (const auto& e : graph.edges) file.edges.push_back({e.from, e.to, e.T_from_to, e.information});
  return file;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn-posegraph: optimise a 2D pose graph (g2o or TORO) and write it as g2o", "cairn-posegraph"};
  std::string input, output, init = "file", cost = "sesync";
  int iterations = 100;
  bool skip_bad_lines = false;
  app.add_option("graph", input, "pose graph: .g2o (g2o) or .graph (TORO)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", output, "write the optimised graph here (g2o)");
  app.add_option("--init", init, "initial guess: file, odometry or chordal")
      ->check(CLI::IsMember({"file", "odometry", "chordal"}));
  app.add_option("--cost", cost, "cost minimised: sesync (SE-Sync objective) or g2o (chi^2)")
      ->check(CLI::IsMember({"sesync", "g2o"}));
  app.add_option("--iterations", iterations, "largest number of solver iterations")->check(CLI::PositiveNumber);
  app.add_flag("--skip-bad-lines", skip_bad_lines, "optimise even when some lines did not parse");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_st("stderr"));  // stdout carries the results

  try {
    const auto format = cairn::io::poseGraphFormatFromPath(input);
    if (!format) {
      spdlog::error("{}: unknown pose graph format (expected .g2o or .graph)", input);
      return 2;
    }
    const auto file = cairn::io::readPoseGraph(input, *format);
    for (const auto& example : file.skips.examples()) spdlog::warn("{}", example);
    const int64_t bad = file.skips.countStartingWith("bad ");
    std::printf("%s: %zu vertices, %zu edges, %lld lines skipped (%lld did not parse)\n", input.c_str(),
                file.graph.vertices.size(), file.graph.edges.size(), static_cast<long long>(file.skips.total()),
                static_cast<long long>(bad));
    if (bad > 0 && !skip_bad_lines) {
      spdlog::error("{}: {} lines did not parse or are unusable; refusing to optimise a partial graph "
                    "(--skip-bad-lines to force)", input, bad);
      return 1;
    }
    if (file.graph.edges.empty()) {
      spdlog::error("{}: no edges read", input);
      return 1;
    }

    cairn::mapping::GraphOptimizationOptions options;
    options.initialization = init == "file" ? "given" : init == "odometry" ? "spanning_tree" : "chordal";
    options.cost = cost;
    options.solver.max_num_iterations = iterations;
    auto graph = toGraph2d(file.graph);
    const auto start = std::chrono::steady_clock::now();
    const auto result = cairn::mapping::optimizeGraph(options, &graph);
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!result.ok) {
      spdlog::error("{}: {}", input, result.error);
      return 1;
    }
    std::printf("init: %s\ncost: %s\n", init.c_str(), cost.c_str());
    std::printf("sesync_objective_initial: %.9g\nsesync_objective_final: %.9g\n", result.sesync_objective_initial,
                result.sesync_objective_final);
    std::printf("iterations: %d\nsolver_time_s: %.3f\ntotal_time_s: %.3f\ntermination: %s\n",
                result.summary.iterations, result.summary.time_s, total_s, result.summary.termination.c_str());
    if (result.summary.termination != "CONVERGENCE") {
      spdlog::warn("{}: solver stopped with {} after {} iterations (--iterations to raise the limit)", input,
                   result.summary.termination, result.summary.iterations);
    }
    if (!output.empty()) {
      cairn::io::writeG2o(output, toPoseGraph(graph));
      std::printf("wrote: %s\n", output.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
