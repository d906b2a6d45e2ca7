// The config patch of cairn-calibrate names, for every effect it can correct, a key of a
// config a process of the stack reads: applied to that config in configs/, each key must
// load with that process's strict options and come back with the patched value.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include <yaml-cpp/yaml.h>

#include "base_options.h"
#include "calib/report.h"
#include "calib/wheel_effects.h"
#include "fusion_process_options.h"
#include "lidar_options.h"
#include "mapper_options.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

// The process options each patched file is loaded with, returned as YAML.
const std::map<std::string, std::function<std::string(const std::string&)>>& loaders() {
  static const std::map<std::string, std::function<std::string(const std::string&)>> m{
      {"drivers/base.yaml",
       [](const std::string& p) { return options::toYaml(options::loadFile<drivers::BaseDriverOptions>(p)); }},
      {"drivers/lidar.yaml",
       [](const std::string& p) { return options::toYaml(options::loadFile<drivers::LidarDriverOptions>(p)); }},
      {"fusion.yaml",
       [](const std::string& p) { return options::toYaml(options::loadFile<fusion::FusionProcessOptions>(p)); }},
      {"mapper.yaml",
       [](const std::string& p) { return options::toYaml(options::loadFile<mapper::MapperProcessOptions>(p)); }},
  };
  return m;
}

// The value at a dotted key; const access, so that nothing is created on the way.
YAML::Node lookup(const YAML::Node& node, const std::string& dotted) {
  const size_t dot = dotted.find('.');
  const YAML::Node child = node[dotted.substr(0, dot)];
  if (dot == std::string::npos || !child) return child;
  return lookup(child, dotted.substr(dot + 1));
}

// Sets a dotted key in a (nested) map.
void assign(YAML::Node root, const std::string& dotted, const YAML::Node& value) {
  const size_t dot = dotted.find('.');
  if (dot == std::string::npos) {
    root[dotted] = value;
    return;
  }
  const std::string head = dotted.substr(0, dot);
  if (!root[head]) root[head] = YAML::Node(YAML::NodeType::Map);
  assign(root[head], dotted.substr(dot + 1), value);
}

std::vector<EffectEstimate> everyEffectOffIdentity() {
  DeclaredModel declared;
  declared.odometry.wheel_radius_left_m = declared.odometry.wheel_radius_right_m = 0.077;
  declared.odometry.track_width_m = 0.33;
  declared.T_base_laser = Pose2(0.1, 0.0, 0.0);
  declared.lidar_latency_correction_s = 0.01;
  std::vector<EffectEstimate> out;
  std::vector<std::unique_ptr<Effect>> effects;
  for (const auto& name : builtinEffectNames()) effects.push_back(makeEffect(name, declared));
  effects.push_back(std::make_unique<RegionSlipEffect>(declared, Eigen::Vector4d(0, 0, 1, 1)));
  for (const auto& effect : effects) {
    std::vector<double> p = effect->identity();
    for (size_t i = 0; i < p.size(); ++i) p[i] += 0.013 * static_cast<double>(i + 1);
    EffectEstimate e;
    e.name = effect->name();
    e.patch = effect->patch(p.data());
    out.push_back(e);
  }
  return out;
}

}  // namespace

TEST_CASE("every key of the config patch loads with the strict options of the process that reads it") {
  const std::vector<EffectEstimate> effects = everyEffectOffIdentity();
  const YAML::Node patch = YAML::Load(configPatchYaml(effects));
  REQUIRE(patch.IsMap());
  const auto dir = std::filesystem::temp_directory_path() / ("cairn_calib_patch_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  int keys = 0;
  for (const auto& file : patch) {
    const std::string name = file.first.as<std::string>();
    INFO("patched file " << name);
    if (name == kCalibratorOnly) continue;  // read by cairn-calibrate --apply (libs/calib/patch_test.cpp)
    REQUIRE(loaders().count(name) == 1);  // a file no process of the stack reads is a defect
    YAML::Node patched(YAML::NodeType::Map);
    // mapper.yaml is the mapper config the log was mapped with (CONFIG_DIR/mapper.yaml).
    const std::string base = name == "mapper.yaml" ? "configs/calib/sim/mapper.yaml" : "configs/" + name;
    patched["extends"] = std::filesystem::absolute(base).string();
    for (const auto& key : file.second) assign(patched, key.first.as<std::string>(), key.second);
    const std::string path = (dir / (std::to_string(keys) + ".yaml")).string();
    std::ofstream(path) << YAML::Dump(patched) << "\n";
    const YAML::Node loaded = YAML::Load(loaders().at(name)(path));
    for (const auto& key : file.second) {
      const std::string k = key.first.as<std::string>();
      INFO("key " << k);
      const YAML::Node value = lookup(loaded, k);
      INFO("loaded: " << YAML::Dump(loaded));
      REQUIRE(value);
      if (key.second.IsSequence()) {
        REQUIRE(value.size() == key.second.size());
        for (size_t i = 0; i < value.size(); ++i) CHECK(value[i].as<double>() == Approx(key.second[i].as<double>()));
      } else {
        CHECK(value.as<double>() == Approx(key.second.as<double>()));
      }
      ++keys;
    }
  }
  std::filesystem::remove_all(dir);
  // wheel radii 2, track width 1, lidar mount 1, time offset 1, gyro 2, range scale 1,
  // range bias 1; region slip and lidar sweep none (the calibrator's own section).
  CHECK(keys == 9);
}

TEST_CASE("the time offset is added to the latency correction the log was recorded with") {
  const auto effects = everyEffectOffIdentity();
  for (const auto& e : effects) {
    if (e.name != "lidar_time_offset") continue;
    REQUIRE(e.patch.size() == 1);
    CHECK(e.patch[0].value[0] == Approx(0.01 + 0.013));
  }
}

}  // namespace cairn::calib
