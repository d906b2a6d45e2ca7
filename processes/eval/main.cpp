// cairn-eval: accuracy of a trajectory.
//
//   cairn-eval relations --trajectory traj.tum --relations intel.relations [--json]
//   cairn-eval ate --trajectory est.tum --ground-truth gt.tum [--json]
//   cairn-eval map --map map.yaml [--ground-truth gt.yaml | --sim-config sim.yaml] [--json]
//
// Poses are looked up by stamp: the nearest within --tolerance (default 1 ms), or
// --lookup interpolate between neighbours that are both within it. Stamps without a
// pose are reported as missing, never filled in. A file with a bad line (one that does
// not parse, an absurd value, a quaternion that is not a rotation) is refused (exit 1)
// with the line named: a metric over part of a file would look like a result. The map
// metrics are defined in libs/eval/map_quality.h and in `cairn-eval map --help`.

#include <cstdio>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "io/relations_reader.h"
#include "io/tum.h"
#include "map_command.h"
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

// Warns of every skipped line; throws when any of them was bad.
void checkSkips(const std::string& path, const cairn::io::Skips& skips) {
  for (const auto& example : skips.examples()) spdlog::warn("{}", example);
  const int64_t bad = skips.countStartingWith("bad ");
  if (bad > 0) throw std::runtime_error(path + ": " + std::to_string(bad) + " bad lines (named above); refusing to evaluate");
}

cairn::io::Trajectory loadTum(const std::string& path) {
  auto tum = cairn::io::readTum(path);
  checkSkips(path, tum.skips);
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
  CLI::App app{"cairn-eval: trajectory accuracy and map quality metrics", "cairn-eval"};
  app.require_subcommand(1);
  Common common;
  std::string relations_path, ground_truth_path;
  auto* relations = app.add_subcommand("relations", "Kuemmerle et al. 2009 relative-pose errors");
  addCommon(relations, &common);
  relations->add_option("--relations", relations_path, ".relations file")->required()->check(CLI::ExistingFile);
  auto* ate = app.add_subcommand("ate", "absolute trajectory error after SE(2) alignment");
  addCommon(ate, &common);
  ate->add_option("--ground-truth", ground_truth_path, "TUM ground truth")->required()->check(CLI::ExistingFile);
  cairn::evaltool::MapCommand map_command;
  auto* map = cairn::evaltool::addMapCommand(app, &map_command);
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_st("stderr"));  // stdout carries the results

  try {
    if (map->parsed()) return cairn::evaltool::runMapCommand(map_command);
    const cairn::eval::LookupOptions lookup{*cairn::eval::lookupFromName(common.lookup),
                                            cairn::secondsToUtime(common.tolerance_s)};
    const auto trajectory = loadTum(common.trajectory);
    if (relations->parsed()) {
      const auto file = cairn::io::readRelations(relations_path);
      checkSkips(relations_path, file.skips);
      const auto result = cairn::eval::evaluateRelations(trajectory, file.relations, lookup);
      auto json = cairn::evaltool::toJson(result);
      cairn::evaltool::checkFinite(json);
      json["relations"] = relations_path;
      print(common, lookup, json, cairn::evaltool::toText(result));
      return result.used > 0 ? 0 : 1;
    }
    const auto result = cairn::eval::evaluateAte(trajectory, loadTum(ground_truth_path), lookup);
    auto json = cairn::evaltool::toJson(result);
    cairn::evaltool::checkFinite(json);
    json["ground_truth"] = ground_truth_path;
    print(common, lookup, json, cairn::evaltool::toText(result));
    return result.used > 1 ? 0 : 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
