// cairn-calibrate end to end on simulated logs whose robot differs from the declared
// configs by several known effects, by the lidar offset, or by none: the report must name
// exactly those effects and recover their parameters within the targets of issue 11.
// Every single-effect preset runs in bench/calib (too slow for CI together).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;
constexpr double kDurationS = 90.0;

struct Expected {
  std::string effect, parameter;
  double value, tolerance;
};

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_calib_test_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

nlohmann::json calibratePreset(const std::string& preset) {
  const std::string dir = tempDir(preset), log = dir + "/sim.lcmlog", report = dir + "/report";
  testing::ChildProcess sim({testing::binDir() + "/cairn-sim", "--config", "configs/sim/calib_" + preset + ".yaml",
                             "--duration", std::to_string(kDurationS), "-o", log},
                            dir + "/sim.txt");
  REQUIRE(sim.waitFor(60s) == 0);
  testing::ChildProcess calibrate({testing::binDir() + "/cairn-calibrate", "--log", log, "--config",
                                   "configs/calib/sim_ci", "--report", report},
                                  dir + "/calibrate.txt");
  const auto code = calibrate.waitFor(300s);
  if (code != 0) {
    std::ifstream console(dir + "/calibrate.txt");
    FAIL("cairn-calibrate exited with " << code.value_or(-1) << ": " << std::string(std::istreambuf_iterator<char>(console), {}));
  }
  std::ifstream in(report + "/report.json");
  nlohmann::json j = nlohmann::json::parse(in);
  for (const char* file : {"report.md", "config_patch.yaml", "residuals_heading_rad.svg"}) {
    CHECK(std::filesystem::file_size(report + "/" + file) > 0);
  }
  std::filesystem::remove_all(dir);
  return j;
}

void check(const std::string& preset, const std::vector<Expected>& expected) {
  const nlohmann::json report = calibratePreset(preset);
  std::map<std::string, nlohmann::json> found;
  for (const auto& e : report.at("effects")) found[e.at("name")] = e;
  std::set<std::string> wanted;
  for (const auto& x : expected) wanted.insert(x.effect);
  INFO("effects found: " << report.at("effects").dump());
  CHECK(found.size() == wanted.size());
  for (const auto& x : expected) {
    REQUIRE(found.count(x.effect) == 1);
    const double value = found[x.effect].at("parameters").at(x.parameter).get<double>();
    INFO(x.effect << "." << x.parameter << " = " << value << ", true " << x.value);
    CHECK(std::abs(value - x.value) <= x.tolerance);
    CHECK(found[x.effect].at("stddev").contains(x.parameter));
  }
  CHECK(report.contains("before"));
  CHECK(report.contains("after"));
  CHECK(report.contains("config_patch"));
  CHECK(report.at("before").contains("scan_residual_rms_m"));
  CHECK(report.at("after").at("scan_residual_matched_fraction").get<double>() > 0.5);
  if (!expected.empty()) {
    CHECK(report.at("after").at("odometry_translation_rmse_m").get<double>() <=
          report.at("before").at("odometry_translation_rmse_m").get<double>());
  }
}

}  // namespace

TEST_CASE("cairn-calibrate finds nothing on the preset with no undeclared effect") { check("none", {}); }

TEST_CASE("cairn-calibrate recovers the lidar offset within 1 cm") {
  check("lidar_offset", {{"lidar_mount", "offset_x_m", -0.04, 0.01}, {"lidar_mount", "offset_y_m", 0.03, 0.01}});
}

// The preset also scales the ranges by 1.02; the range scale (seen only against the
// wheels) is not yet recovered reliably on short logs (bench/calib/README.md), so only
// the bias, found from the scans alone, is checked here.
TEST_CASE("cairn-calibrate recovers the range bias from the scans within 1 cm") {
  const nlohmann::json report = calibratePreset("range");
  const nlohmann::json* bias = nullptr;
  for (const auto& e : report.at("effects")) {
    if (e.at("name") == "range_bias") bias = &e;
  }
  INFO("effects found: " << report.at("effects").dump());
  REQUIRE(bias != nullptr);
  CHECK(std::abs(bias->at("parameters").at("range_bias_m").get<double>() - 0.03) <= 0.01);
  CHECK(report.at("config_patch").at("drivers/lidar.yaml").contains("revolution.range_bias_m"));
}

TEST_CASE("cairn-calibrate names every effect of the combined preset and recovers each") {
  check("combined", {{"wheel_radii", "radius_ratio_right_left", 1.005, 0.001 * 1.005},
                     {"track_width", "track_width_m", 0.33 * 1.03, 0.01 * 0.33 * 1.03},
                     {"lidar_mount", "offset_yaw_deg", 1.0, 0.2},
                     {"lidar_time_offset", "lidar_time_offset_s", 0.02, 0.005},
                     {"gyro_bias_scale", "gyro_bias_radps", 0.005, 0.001}});
}

}  // namespace cairn
