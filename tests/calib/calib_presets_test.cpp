// cairn-calibrate end to end on simulated logs whose robot differs from the declared
// configs by several known effects, by the lidar offset, the range calibration, a slip
// region, or by none: the report must name exactly those effects and recover their
// parameters within the targets of issue 11. Every single-effect preset runs in
// bench/calib (too slow for CI together).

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

nlohmann::json calibratePreset(const std::string& preset, double duration_s = kDurationS) {
  const std::string dir = tempDir(preset), log = dir + "/sim.lcmlog", report = dir + "/report";
  testing::ChildProcess sim({testing::binDir() + "/cairn-sim", "--config", "configs/sim/calib_" + preset + ".yaml",
                             "--duration", std::to_string(duration_s), "-o", log},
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

nlohmann::json check(const std::string& preset, const std::vector<Expected>& expected, double duration_s = kDurationS) {
  const nlohmann::json report = calibratePreset(preset, duration_s);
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
  return report;
}

}  // namespace

TEST_CASE("cairn-calibrate finds nothing on the preset with no undeclared effect") { check("none", {}); }

TEST_CASE("cairn-calibrate recovers the lidar offset within 1 cm") {
  check("lidar_offset", {{"lidar_mount", "offset_x_m", -0.04, 0.01}, {"lidar_mount", "offset_y_m", 0.03, 0.01}});
}

// Ranges 2 % long plus 3 cm: the scale is seen against the wheels (SLAM's world is scaled
// by it), the bias from the scans alone. Two minutes: on 90 s the scale lands 0.21 % low
// (bench/calib/README.md).
TEST_CASE("cairn-calibrate recovers the range scale within 0.2 % and the range bias within 1 cm") {
  const nlohmann::json report =
      check("range", {{"range_scale", "range_scale", 1.02, 0.002 * 1.02}, {"range_bias", "range_bias_m", 0.03, 0.01}}, 120.0);
  CHECK(report.at("config_patch").at("drivers/lidar.yaml").contains("revolution.range_scale"));
  CHECK(report.at("config_patch").at("drivers/lidar.yaml").contains("revolution.range_bias_m"));
}

// A wet floor (world box x 19..26, y 4..10 m) where the base covers 75 % of the wheel
// travel; both halves of the two-minute route cross it. SLAM's map frame starts at the
// robot's initial pose (5, 5, 0) in the world.
TEST_CASE("cairn-calibrate finds the slip region and its slip ratio within 0.03") {
  const nlohmann::json report = check("slip_region", {{"region_slip", "slip_ratio", 0.25, 0.03}}, 120.0);
  for (const auto& e : report.at("effects")) {
    if (e.at("name") != "region_slip") continue;
    const auto& p = e.at("parameters");
    const double x = 0.5 * (p.at("box_x_min_m").get<double>() + p.at("box_x_max_m").get<double>()) + 5.0;
    const double y = 0.5 * (p.at("box_y_min_m").get<double>() + p.at("box_y_max_m").get<double>()) + 5.0;
    INFO("box centre in the world (" << x << ", " << y << ")");
    CHECK((x > 19.0 && x < 26.0 && y > 4.0 && y < 10.0));
  }
  CHECK(report.at("not_patched").size() == 1);
}

TEST_CASE("cairn-calibrate names every effect of the combined preset and recovers each") {
  check("combined", {{"wheel_radii", "radius_ratio_right_left", 1.005, 0.001 * 1.005},
                     {"track_width", "track_width_m", 0.33 * 1.03, 0.01 * 0.33 * 1.03},
                     {"lidar_mount", "offset_yaw_deg", 1.0, 0.2},
                     {"lidar_time_offset", "lidar_time_offset_s", 0.02, 0.005},
                     {"gyro_bias_scale", "gyro_bias_radps", 0.005, 0.001}});
}

}  // namespace cairn
