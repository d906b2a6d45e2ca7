// cairn-bench-calib: cairn-calibrate on every simulator preset of configs/sim/calib_*.yaml;
// a table of the effects named and the parameters recovered against the simulator's
// truth and the targets, plus the held-out errors before and after and the run
// time, as Markdown on stdout and JSON (--json). Run from the repository root:
//   build/bin/cairn-bench-calib --duration 120 --json bench/calib/results.json

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace {

struct Truth {
  std::string effect, parameter;
  double value, target;  // the recovered value must be within target
};

struct Preset {
  std::string name;
  std::vector<Truth> truth;
};

const std::vector<Preset> kPresets = {
    {"none", {}},
    {"wheel_radii", {{"wheel_radii", "radius_ratio_right_left", 1.006 / 0.998, 0.001 * 1.006 / 0.998}}},
    {"track_width", {{"track_width", "track_width_m", 0.33 * 1.04, 0.01 * 0.33 * 1.04}}},
    {"lidar_yaw", {{"lidar_mount", "offset_yaw_deg", 1.5, 0.2}}},
    {"lidar_offset", {{"lidar_mount", "offset_x_m", -0.04, 0.01}, {"lidar_mount", "offset_y_m", 0.03, 0.01}}},
    {"time_offset", {{"lidar_time_offset", "lidar_time_offset_s", 0.03, 0.005}}},
    {"gyro", {{"gyro_bias_scale", "gyro_bias_radps", 0.008, 0.001}, {"gyro_bias_scale", "gyro_scale", 1.02, 0.005}}},
    {"range", {{"range_scale", "range_scale", 1.02, 0.002 * 1.02}, {"range_bias", "range_bias_m", 0.03, 0.01}}},
    {"slip_region", {{"region_slip", "slip_ratio", 0.25, 0.03}}},
    {"combined",
     {{"wheel_radii", "radius_ratio_right_left", 1.005, 0.001 * 1.005},
      {"track_width", "track_width_m", 0.33 * 1.03, 0.01 * 0.33 * 1.03},
      {"lidar_mount", "offset_yaw_deg", 1.0, 0.2},
      {"lidar_time_offset", "lidar_time_offset_s", 0.02, 0.005},
      {"gyro_bias_scale", "gyro_bias_radps", 0.005, 0.001}}},
};

std::string beside(const std::string& name) {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / name).string();
}

int run(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cairn-bench-calib: cairn-calibrate on every calibration preset"};
  double duration_s = 120.0;
  std::string config = "configs/calib/sim", json_path, work = "/tmp/cairn_bench_calib";
  app.add_option("--duration", duration_s, "simulated seconds per preset");
  app.add_option("--config", config, "cairn-calibrate config directory");
  app.add_option("--json", json_path, "also write the results here");
  app.add_option("--work", work, "scratch directory");
  CLI11_PARSE(app, argc, argv);

  nlohmann::json results = nlohmann::json::array();
  int failures = 0;
  std::printf("| preset | effects named | parameter | true | recovered | ± | target | ok | held-out heading RMSE "
              "before → after (deg) | held-out scan-to-map RMS before → after (mm) | s |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Preset& preset : kPresets) {
    const std::string dir = work + "/" + preset.name, log = dir + "/sim.lcmlog", report = dir + "/report";
    std::filesystem::create_directories(dir);
    const auto start = std::chrono::steady_clock::now();
    const int sim = run(beside("cairn-sim") + " --config configs/sim/calib_" + preset.name + ".yaml --duration " +
                        std::to_string(duration_s) + " -o " + log);
    const int cal = sim == 0 ? run(beside("cairn-calibrate") + " --log " + log + " --config " + config + " --report " + report)
                             : -1;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (cal != 0) {
      std::printf("| %s | run failed | | | | | | no | | | %.1f |\n", preset.name.c_str(), seconds);
      ++failures;
      continue;
    }
    std::ifstream in(report + "/report.json");
    const nlohmann::json r = nlohmann::json::parse(in);
    std::map<std::string, nlohmann::json> found;
    std::string named;
    for (const auto& e : r.at("effects")) {
      found[e.at("name")] = e;
      named += (named.empty() ? "" : ", ") + e.at("name").get<std::string>();
    }
    std::set<std::string> wanted;
    for (const auto& t : preset.truth) wanted.insert(t.effect);
    bool right_names = found.size() == wanted.size();
    for (const auto& w : wanted) right_names = right_names && found.count(w);
    nlohmann::json row{{"preset", preset.name}, {"effects", named}, {"right_effects", right_names},
                       {"seconds", seconds}, {"before", r.at("before")}, {"after", r.at("after")},
                       {"slam_vs_ground_truth", r.at("slam_vs_ground_truth")}, {"parameters", nlohmann::json::array()}};
    const std::string heading = std::to_string(r.at("before").at("odometry_heading_rmse_deg").get<double>()).substr(0, 5) +
                                " → " + std::to_string(r.at("after").at("odometry_heading_rmse_deg").get<double>()).substr(0, 5);
    char scan[64];
    std::snprintf(scan, sizeof(scan), "%.1f → %.1f", 1000.0 * r.at("before").value("scan_residual_rms_m", NAN),
                  1000.0 * r.at("after").value("scan_residual_rms_m", NAN));
    if (preset.truth.empty()) {
      std::printf("| %s | %s | | | | | | %s | %s | %s | %.1f |\n", preset.name.c_str(),
                  named.empty() ? "none" : named.c_str(), right_names ? "yes" : "no", heading.c_str(), scan, seconds);
      failures += right_names ? 0 : 1;
    }
    for (const Truth& t : preset.truth) {
      double value = NAN, sd = NAN;
      if (found.count(t.effect)) {
        value = found[t.effect].at("parameters").value(t.parameter, NAN);
        const auto& s = found[t.effect].at("stddev").at(t.parameter);
        sd = s.is_number() ? s.get<double>() : NAN;
      }
      const bool ok = right_names && std::abs(value - t.value) <= t.target;
      failures += ok ? 0 : 1;
      std::printf("| %s | %s | %s.%s | %.6g | %.6g | %.2g | %.2g | %s | %s | %s | %.1f |\n", preset.name.c_str(),
                  named.c_str(), t.effect.c_str(), t.parameter.c_str(), t.value, value, sd, t.target, ok ? "yes" : "no",
                  heading.c_str(), scan, seconds);
      row["parameters"].push_back({{"effect", t.effect}, {"parameter", t.parameter}, {"true", t.value},
                                   {"recovered", value}, {"stddev", sd}, {"target", t.target}, {"ok", ok}});
    }
    results.push_back(row);
  }
  if (!json_path.empty()) std::ofstream(json_path) << nlohmann::json{{"duration_s", duration_s}, {"config", config},
                                                                       {"presets", results}}.dump(2) << "\n";
  std::printf("\n%d of the checks missed their target\n", failures);
  return failures == 0 ? 0 : 1;
}
