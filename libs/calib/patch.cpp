#include "calib/patch.h"

#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "calib/sensor_effects.h"
#include "calib/wheel_effects.h"

namespace cairn::calib {
namespace {

void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::vector<double>>* out) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      flatten(entry.second, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (node.IsSequence()) {
    std::vector<double> values;
    for (const auto& v : node) values.push_back(v.as<double>());
    (*out)[prefix] = values;
  } else if (node.IsScalar()) {
    (*out)[prefix] = {node.as<double>()};
  }
}

// The value of file/key if present (and of the right size).
const std::vector<double>* value(const PatchMap& patch, const std::string& file, const std::string& key, size_t size,
                                 std::set<std::string>* used) {
  const auto f = patch.find(file);
  if (f == patch.end()) return nullptr;
  const auto k = f->second.find(key);
  if (k == f->second.end()) return nullptr;
  if (k->second.size() != size) {
    throw std::runtime_error(file + ": " + key + ": expected " + std::to_string(size) + " value(s)");
  }
  used->insert(file + ": " + key);
  return &k->second;
}

}  // namespace

PatchMap readPatch(const std::string& path) {
  PatchMap out;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) return out;  // "{}" or empty: nothing to apply
    for (const auto& file : root) flatten(file.second, "", &out[file.first.as<std::string>()]);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return out;
}

PatchModel modelFromPatch(const PatchMap& patch, const DeclaredModel& declared) {
  PatchModel out;
  std::set<std::string> used;
  auto add = [&](std::shared_ptr<const Effect> effect, std::vector<double> p) {
    out.model.effects.push_back(std::move(effect));
    out.model.parameters.push_back(std::move(p));
  };
  const auto& odometry = declared.odometry;
  const auto* left = value(patch, "drivers/base.yaml", "odometry.wheel_radius_left_m", 1, &used);
  const auto* right = value(patch, "drivers/base.yaml", "odometry.wheel_radius_right_m", 1, &used);
  if (left || right) {
    add(std::make_shared<WheelRadiiEffect>(declared), {left ? (*left)[0] / odometry.wheel_radius_left_m : 1.0,
                                                       right ? (*right)[0] / odometry.wheel_radius_right_m : 1.0});
  }
  if (const auto* v = value(patch, "drivers/base.yaml", "odometry.track_width_m", 1, &used)) {
    add(std::make_shared<TrackWidthEffect>(declared), {(*v)[0] / odometry.track_width_m});
  }
  if (const auto* v = value(patch, "mapper.yaml", "process.lidar_mount_xyyaw", 3, &used)) {
    const Pose2 offset = declared.T_base_laser.inverse() * Pose2((*v)[0], (*v)[1], (*v)[2]);
    add(std::make_shared<LidarMountEffect>(declared), {offset.x(), offset.y(), offset.yaw()});
  }
  if (const auto* v = value(patch, "drivers/lidar.yaml", "driver.latency_correction_s", 1, &used)) {
    add(std::make_shared<TimeOffsetEffect>(declared), {(*v)[0] - declared.lidar_latency_correction_s});
  }
  if (const auto* v = value(patch, "drivers/lidar.yaml", "revolution.range_scale", 1, &used)) {
    add(std::make_shared<RangeScaleEffect>(declared), {(*v)[0] / declared.lidar_range_scale});
  }
  if (const auto* v = value(patch, "drivers/lidar.yaml", "revolution.range_bias_m", 1, &used)) {
    add(std::make_shared<RangeBiasEffect>(declared),
        {((*v)[0] - declared.lidar_range_bias_m) / declared.lidar_range_scale});
  }
  const auto* bias = value(patch, "fusion.yaml", "imu.gyro_bias_radps", 1, &used);
  const auto* scale = value(patch, "fusion.yaml", "imu.gyro_scale", 1, &used);
  if (bias || scale) add(std::make_shared<GyroEffect>(declared), {bias ? (*bias)[0] : 0.0, scale ? (*scale)[0] : 1.0});
  if (const auto* v = value(patch, kCalibratorOnly, "lidar_sweep.sweep_s", 1, &used)) {
    add(std::make_shared<LidarSweepEffect>(declared), {(*v)[0]});
  }
  const auto* slip = value(patch, kCalibratorOnly, "region_slip.slip_ratio", 1, &used);
  const auto* box = value(patch, kCalibratorOnly, "region_slip.box_xyxy_m", 4, &used);
  if (slip && box) {
    add(std::make_shared<RegionSlipEffect>(declared, Eigen::Vector4d((*box)[0], (*box)[1], (*box)[2], (*box)[3])),
        {(*slip)[0]});
  }
  for (const auto& [file, keys] : patch) {
    for (const auto& [key, v] : keys) {
      if (!used.count(file + ": " + key)) out.ignored.push_back(file + ": " + key);
    }
  }
  return out;
}

}  // namespace cairn::calib
