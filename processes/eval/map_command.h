#pragma once

// cairn-eval map: the quality of an occupancy map (libs/eval/map_quality.h), alone or
// against a ground truth (a PGM+YAML map, or a cairn-sim config's world rasterised).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "eval/map_quality.h"

namespace cairn::evaltool {

struct MapCommand {
  std::string map;           // map_server YAML under test
  std::string ground_truth;  // map_server YAML, or
  std::string sim_config;    // cairn-sim config whose world is the truth
  std::vector<double> T_gt_map;  // x y yaw(deg); empty: identity, or the sim's initial pose
  eval::MapQualityOptions options;
  bool json = false;
};

CLI::App* addMapCommand(CLI::App& app, MapCommand* command);

// Prints the report on stdout; returns the exit code. Throws std::exception with the reason
// when a file does not load or there is nothing to score.
int runMapCommand(const MapCommand& command);

}  // namespace cairn::evaltool
