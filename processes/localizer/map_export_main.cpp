// cairn-map-export: a PGM+YAML map for cairn-localizer, from a simulator config's world
// or from the last MAP in a log (cairn-mapper's offline output):
//   cairn-map-export --sim-config configs/sim.yaml -o /tmp/world.yaml
//   cairn-map-export --log mapper_out.lcmlog [--channel MAP] -o /tmp/map.yaml

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "core/options.h"
#include "sim/sim_options.h"
#include "sim/simulator.h"
#include "map_in_log.h"
#include "world_map.h"

int main(int argc, char** argv) {
  CLI::App app{"cairn-map-export: a PGM+YAML map from a simulated world or a MAP in a log", "cairn-map-export"};
  std::string sim_config, log, channel = "MAP", output;
  double resolution_m = 0.05;
  auto* sim = app.add_option("--sim-config", sim_config, "simulator config whose world to rasterize");
  app.add_option("--log", log, "LCM log whose last MAP to save")->excludes(sim);
  app.add_option("--channel", channel, "map channel in the log");
  app.add_option("--resolution", resolution_m, "cell size for --sim-config (m)")->check(CLI::Range(0.005, 1.0));
  app.add_option("-o,--output", output, "output map YAML (the PGM goes beside it)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    cairn::localization::LocalizationMap map;
    if (!sim_config.empty()) {
      const auto options = cairn::options::loadFile<cairn::sim::SimOptions>(sim_config);
      const auto world = cairn::sim::loadWorld(options.world);
      const auto& start = options.initial_pose_xyyaw;
      map = cairn::localizer::worldMap(*world, Eigen::Vector2d(start.x, start.y), resolution_m);
    } else if (!log.empty()) {
      map = cairn::localizer::lastMapInLog(log, channel);
    } else {
      std::fprintf(stderr, "cairn-map-export: give --sim-config or --log\n");
      return 2;
    }
    cairn::localization::writeMapServer(output, map);
    std::printf("cairn-map-export: %d x %d cells at %.3f m -> %s\n", map.width, map.height, map.resolution_m,
                output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cairn-map-export: %s\n", e.what());
    return 1;
  }
  return 0;
}
