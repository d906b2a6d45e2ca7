#include "calib/sensor_effects.h"

#include "core/angles.h"

namespace cairn::calib {

Pose2 LidarMountEffect::slamIncrement(const double* p, const Pose2& T_base_increment) const {
  const Pose2 C = declared_.T_base_laser * Pose2(p[0], p[1], p[2]) * declared_.T_base_laser.inverse();
  return C.inverse() * T_base_increment * C;
}

std::vector<ReportedValue> LidarMountEffect::report(const double* p) const {
  const Pose2 mount = trueMount(p);
  return {{"offset_x_m", p[0]},        {"offset_y_m", p[1]},        {"offset_yaw_deg", radToDeg(p[2])},
          {"mount_x_m", mount.x()}, {"mount_y_m", mount.y()}, {"mount_yaw_rad", mount.yaw()}};
}

std::vector<PatchEntry> LidarMountEffect::patch(const double* p) const {
  const Pose2 mount = trueMount(p);
  return {{"mapper.yaml", "process.lidar_mount_xyyaw", {mount.x(), mount.y(), mount.yaw()}}};
}

}  // namespace cairn::calib

#include "calib/wheel_effects.h"

namespace cairn::calib {

std::vector<std::string> builtinEffectNames() {
  return {"wheel_radii", "track_width", "lidar_mount",  "lidar_time_offset", "gyro_bias_scale",
          "range_scale", "range_bias",  "lidar_sweep"};
}

std::unique_ptr<Effect> makeEffect(const std::string& name, const DeclaredModel& declared) {
  if (name == "wheel_radii") return std::make_unique<WheelRadiiEffect>(declared);
  if (name == "track_width") return std::make_unique<TrackWidthEffect>(declared);
  if (name == "lidar_mount") return std::make_unique<LidarMountEffect>(declared);
  if (name == "lidar_time_offset") return std::make_unique<TimeOffsetEffect>(declared);
  if (name == "gyro_bias_scale") return std::make_unique<GyroEffect>(declared);
  if (name == "range_scale") return std::make_unique<RangeScaleEffect>(declared);
  if (name == "range_bias") return std::make_unique<RangeBiasEffect>(declared);
  if (name == "lidar_sweep") return std::make_unique<LidarSweepEffect>(declared);
  throw std::invalid_argument("unknown effect '" + name + "'");
}

}  // namespace cairn::calib
