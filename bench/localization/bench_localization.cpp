// Localization benchmark on a simulated run of configs/sim.yaml (the bundled corridor
// world, map rasterized from the world): AMCL update cost per particle and the largest
// particle count at 10 Hz on one core; global localization from random starts (AMCL and
// scan-to-map); kidnapping recovery time.
//   build/bin/cairn-bench-localization [--config configs/localizer/sim.yaml] [--sim configs/sim.yaml]
//                                      [--duration 600] [--starts 20] [--kidnaps 10] [--json build/bench/localization.json]

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "localizer_options.h"
#include "trials.h"

namespace {

using cairn::localization::LocalizerOptions;

cairn::bench::LocalizerMaker maker(const cairn::bench::SimRun& run, LocalizerOptions options, const std::string& algorithm) {
  options.algorithm = algorithm;
  return [&run, options](int seed) {
    LocalizerOptions o = options;
    o.amcl.seed = seed;
    return cairn::localization::makeLocalizer(o, run.map);
  };
}

void printTrials(const char* title, const nlohmann::json& amcl, const nlohmann::json& s2m, const char* key,
                 const char* median_key, const char* median_label) {
  std::printf("\n%s\n| localizer | success | %s |\n|---|---|---|\n", title, median_label);
  for (const auto& [name, j] : {std::pair{"AMCL", &amcl}, std::pair{"scan-to-map", &s2m}}) {
    std::printf("| %s | %d / %d | %.2f |\n", name, (*j)[key].get<int>(), static_cast<int>((*j)["trials"].size()),
                (*j)[median_key].get<double>());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn localization benchmark"};
  std::string config = "configs/localizer/sim.yaml", sim_config = "configs/sim.yaml";
  std::string json_path = "build/bench/localization.json";
  double duration_s = 600.0;
  int starts = 20, kidnaps = 10;
  app.add_option("--config", config, "localizer config (its map_file is not used: the map comes from the world)");
  app.add_option("--sim", sim_config);
  app.add_option("--duration", duration_s)->check(CLI::Range(200.0, 10000.0));
  app.add_option("--starts", starts)->check(CLI::Range(1, 1000));
  app.add_option("--kidnaps", kidnaps)->check(CLI::Range(1, 1000));
  app.add_option("--json", json_path);
  CLI11_PARSE(app, argc, argv);

  const auto options = cairn::options::loadFile<cairn::localizer::LocalizerProcessOptions>(config).localizer;
  const cairn::bench::SimRun run = cairn::bench::simulate(sim_config, duration_s);
  std::printf("simulated %.0f s of %s: %zu scans, map %d x %d at %.2f m\n", duration_s, sim_config.c_str(),
              run.frames.size(), run.map.width, run.map.height, run.map.resolution_m);
  nlohmann::json json;
  json["cost"] = cairn::bench::updateCost(run, options);

  // Scan-to-map matches every beam; AMCL subsamples.
  auto s2m_beams = options.beams;
  s2m_beams.max_beams = 360;
  const auto amcl = maker(run, options, "amcl");
  const auto s2m = maker(run, options, "scan_to_map");
  json["global"]["amcl"] = cairn::bench::globalLocalization(run, amcl, options.beams, starts, 90.0);
  json["global"]["scan_to_map"] = cairn::bench::globalLocalization(run, s2m, s2m_beams, starts, 30.0);
  printTrials("Global localization from a uniform start (error stays < 0.2 m; AMCL 90 s, scan-to-map 30 s windows):",
              json["global"]["amcl"], json["global"]["scan_to_map"], "successes", "median_distance_m", "median distance driven (m)");
  std::printf("median time to settle: AMCL %.1f s, scan-to-map %.1f s; wall per trial %.2f s / %.2f s\n",
              json["global"]["amcl"]["median_time_s"].get<double>(), json["global"]["scan_to_map"]["median_time_s"].get<double>(),
              json["global"]["amcl"]["wall_s_per_trial"].get<double>(),
              json["global"]["scan_to_map"]["wall_s_per_trial"].get<double>());

  json["kidnap"]["amcl"] = cairn::bench::kidnapping(run, amcl, options.beams, kidnaps, 60.0);
  json["kidnap"]["scan_to_map"] = cairn::bench::kidnapping(run, s2m, s2m_beams, kidnaps, 60.0);
  printTrials("Kidnapping (carried along the route, odometry unaware; 60 s window):", json["kidnap"]["amcl"],
              json["kidnap"]["scan_to_map"], "recovered", "median_recovery_s", "median recovery (s)");
  std::printf("median time to the lost flag: AMCL %.1f s, scan-to-map %.1f s\n",
              json["kidnap"]["amcl"]["median_lost_flag_s"].get<double>(),
              json["kidnap"]["scan_to_map"]["median_lost_flag_s"].get<double>());

  std::filesystem::create_directories(std::filesystem::path(json_path).parent_path());
  std::ofstream(json_path) << json.dump(2) << "\n";
  std::printf("\nwrote %s\n", json_path.c_str());
  return 0;
}
