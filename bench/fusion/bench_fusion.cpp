// cairn-bench-fusion: the fusion filters on simulated data with ground truth, on the
// Husky bag against robot_localization's results, and their update cost. Run from
// the repository root; prints markdown and writes build/bench/fusion.json.
//
//   build/bin/cairn-bench-fusion [--duration 300] [--out-dir build/bench] [--skip-husky]

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <CLI/CLI.hpp>

#include "husky_bench.h"
#include "sim_bench.h"
#include "speed_bench.h"

int main(int argc, char** argv) {
  CLI::App app{"cairn-bench-fusion: EKF, UKF and adaptive UKF against ground truth and robot_localization"};
  double duration_s = 300.0;
  std::string out_dir = "build/bench", bag = CAIRN_DATA_DIR "/robot-localization-bags/test1.bag";
  bool skip_husky = false;
  app.add_option("--duration", duration_s, "simulated seconds")->check(CLI::Range(170.0, 3600.0));
  app.add_option("--out-dir", out_dir, "where logs and fusion.json go");
  app.add_option("--bag", bag, "robot_localization's test1.bag");
  app.add_flag("--skip-husky", skip_husky, "leave out the real-data part");
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(out_dir);
    nlohmann::json json;
    const cairn::bench::BenchPart sim = cairn::bench::simBench(out_dir, duration_s);
    std::printf("%s\n", sim.markdown.c_str());
    json["simulation"] = sim.json;
    std::string reason = "skipped (--skip-husky)";
    const auto husky = skip_husky ? std::nullopt : cairn::bench::huskyBench(out_dir, bag, &reason);
    if (husky) {
      std::printf("%s\n", husky->markdown.c_str());
      json["husky"] = husky->json;
    } else {
      std::printf("Husky bag: not run: %s\n\n", reason.c_str());
      json["husky"] = {{"not_run", reason}};
    }
    const cairn::bench::BenchPart speed = cairn::bench::speedBench("configs/fusion.yaml");
    std::printf("%s\n", speed.markdown.c_str());
    json["speed"] = speed.json;
    std::ofstream(out_dir + "/fusion.json") << json.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cairn-bench-fusion: %s\n", e.what());
    return 1;
  }
  return 0;
}
