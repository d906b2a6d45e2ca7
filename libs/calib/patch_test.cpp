#include "calib/patch.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "calib/report.h"
#include "calib/sensor_effects.h"
#include "calib/wheel_effects.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

DeclaredModel declared() {
  DeclaredModel d;
  d.odometry.wheel_radius_left_m = d.odometry.wheel_radius_right_m = 0.077;
  d.odometry.track_width_m = 0.33;
  d.T_base_laser = Pose2(0.145, 0.0, 0.0);
  d.lidar_latency_correction_s = 0.01;
  d.lidar_range_scale = 1.01;
  d.lidar_range_bias_m = 0.002;
  return d;
}

std::string writeText(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("cairn_patch_test_" + std::to_string(getpid()) + name);
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST_CASE("a config patch reads back into the effects and parameters it was written from") {
  std::vector<EffectEstimate> estimates;
  ModelState model;
  std::vector<std::shared_ptr<const Effect>> effects;
  for (const auto& name : builtinEffectNames()) effects.push_back(makeEffect(name, declared()));
  effects.push_back(std::make_shared<RegionSlipEffect>(declared(), Eigen::Vector4d(1, 2, 3, 4)));
  for (const auto& effect : effects) {
    std::vector<double> p = effect->identity();
    for (size_t i = 0; i < p.size(); ++i) p[i] += 0.013 * static_cast<double>(i + 1);
    model.effects.push_back(effect);
    model.parameters.push_back(p);
    estimates.push_back(describeEffect(*effect, p, {}));
  }
  const std::string path = writeText("all.yaml", configPatchYaml(estimates));
  const PatchModel read = modelFromPatch(readPatch(path), declared());
  CHECK(read.ignored.empty());
  REQUIRE(read.model.effects.size() == model.effects.size());
  for (size_t k = 0; k < model.effects.size(); ++k) {
    const std::string name = model.effects[k]->name();
    INFO(name);
    bool found = false;
    for (size_t j = 0; j < read.model.effects.size(); ++j) {
      if (read.model.effects[j]->name() != name) continue;
      found = true;
      REQUIRE(read.model.parameters[j].size() == model.parameters[k].size());
      for (size_t i = 0; i < model.parameters[k].size(); ++i) {
        CHECK(read.model.parameters[j][i] == Approx(model.parameters[k][i]).margin(1e-7));
      }
    }
    CHECK(found);
  }
  std::filesystem::remove(path);
}

TEST_CASE("a patch entry no effect reads is listed, and a bad one names its key") {
  const std::string path = writeText("odd.yaml", "drivers/base.yaml:\n  odometry.ticks_per_revolution: 4096\n"
                                                 "mapper.yaml:\n  process.lidar_mount_xyyaw: [0.1, 0.0]\n");
  CHECK_THROWS_WITH(modelFromPatch(readPatch(path), declared()), Catch::Contains("process.lidar_mount_xyyaw"));
  const std::string ok = writeText("ok.yaml", "drivers/base.yaml:\n  odometry:\n    ticks_per_revolution: 4096\n"
                                              "    track_width_m: 0.363\n");
  const PatchModel read = modelFromPatch(readPatch(ok), declared());
  REQUIRE(read.model.effects.size() == 1);
  CHECK(read.model.parameters[0][0] == Approx(1.1));
  REQUIRE(read.ignored.size() == 1);
  CHECK(read.ignored[0] == "drivers/base.yaml: odometry.ticks_per_revolution");
  CHECK(modelFromPatch(readPatch(writeText("empty.yaml", "{}\n")), declared()).model.effects.empty());
  std::filesystem::remove(path);
  std::filesystem::remove(ok);
}

}  // namespace cairn::calib
