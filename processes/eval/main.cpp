// cairn-eval: accuracy of a trajectory.
//
//   cairn-eval relations --trajectory traj.tum --relations intel.relations [--json]
//   cairn-eval ate --trajectory est.tum --ground-truth gt.tum [--json]
//
// Poses are looked up by stamp: the nearest within --tolerance (default 1 ms), or
// --lookup interpolate between neighbours that are both within it. Stamps without a
// pose are reported as missing, never filled in.

#include <cstdio>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "io/relations_reader.h"
#include "io/tum.h"
#include "report.h"

namespace {

struct Common {
  std::string trajectory;
  std::string lookup = "nearest";
  double tolerance_s = 0.001;
  bool json = false;
};

void addCommon(CLI::App* sub, Common* c) {
  sub->add_option("--trajectory", c->trajectory, "TUM trajectory under test")->required()->check(CLI::ExistingFile);
  sub->add_option("--tolerance", c->tolerance_s, "largest stamp gap (s) to a pose")->check(CLI::NonNegativeNumber);
  sub->add_option("--lookup", c->lookup, "nearest or interpolate")->check(CLI::IsMember({"nearest", "interpolate"}));
  sub->add_flag("--json", c->json, "print JSON instead of text");
}

cairn::io::Trajectory loadTum(const std::string& path) {
  auto tum = cairn::io::readTum(path);
  for (const auto& example : tum.skips.examples()) spdlog::warn("{}", example);
  return tum.trajectory;
}

void print(const Common& c, const cairn::eval::LookupOptions& lookup, nlohmann::json json, const std::string& text) {
  if (c.json) {
    json["trajectory"] = c.trajectory;
    json["lookup"] = cairn::evaltool::toJson(lookup);
    std::puts(json.dump(2).c_str());
  } else {
    std::printf("%s (lookup %s within %g s)\n%s", c.trajectory.c_str(), c.lookup.c_str(), c.tolerance_s, text.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn-eval: trajectory accuracy metrics"};
  app.require_subcommand(1);
  Common common;
  std::string relations_path, ground_truth_path;
  auto* relations = app.add_subcommand("relations", "Kuemmerle et al. 2009 relative-pose errors");
  addCommon(relations, &common);
  relations->add_option("--relations", relations_path, ".relations file")->required()->check(CLI::ExistingFile);
  auto* ate = app.add_subcommand("ate", "absolute trajectory error after SE(2) alignment");
  addCommon(ate, &common);
  ate->add_option("--ground-truth", ground_truth_path, "TUM ground truth")->required()->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_st("stderr"));  // stdout carries the results

  try {
    const cairn::eval::LookupOptions lookup{*cairn::eval::lookupFromName(common.lookup),
                                            cairn::secondsToUtime(common.tolerance_s)};
    const auto trajectory = loadTum(common.trajectory);
    if (relations->parsed()) {
      const auto file = cairn::io::readRelations(relations_path);
      for (const auto& example : file.skips.examples()) spdlog::warn("{}", example);
      const auto result = cairn::eval::evaluateRelations(trajectory, file.relations, lookup);
      auto json = cairn::evaltool::toJson(result);
      json["relations"] = relations_path;
      print(common, lookup, json, cairn::evaltool::toText(result));
      return result.used > 0 ? 0 : 1;
    }
    const auto result = cairn::eval::evaluateAte(trajectory, loadTum(ground_truth_path), lookup);
    auto json = cairn::evaltool::toJson(result);
    json["ground_truth"] = ground_truth_path;
    print(common, lookup, json, cairn::evaltool::toText(result));
    return result.used > 1 ? 0 : 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
