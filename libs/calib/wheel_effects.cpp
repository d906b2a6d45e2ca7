#include "calib/wheel_effects.h"

#include <cstdio>

namespace cairn::calib {

void WheelRadiiEffect::wheels(const double* p, const Eigen::Vector2d&, double* left_m, double* right_m) const {
  *left_m *= p[0];
  *right_m *= p[1];
}

std::vector<ReportedValue> WheelRadiiEffect::report(const double* p) const {
  return {{"wheel_radius_left_m", declared_.odometry.wheel_radius_left_m * p[0]},
          {"wheel_radius_right_m", declared_.odometry.wheel_radius_right_m * p[1]},
          {"radius_ratio_right_left", p[1] * declared_.odometry.wheel_radius_right_m /
                                          (p[0] * declared_.odometry.wheel_radius_left_m)}};
}

std::vector<PatchEntry> WheelRadiiEffect::patch(const double* p) const {
  return {{"drivers/base.yaml", "odometry.wheel_radius_left_m", {declared_.odometry.wheel_radius_left_m * p[0]}},
          {"drivers/base.yaml", "odometry.wheel_radius_right_m", {declared_.odometry.wheel_radius_right_m * p[1]}}};
}

std::vector<ReportedValue> TrackWidthEffect::report(const double* p) const {
  return {{"track_width_m", declared_.odometry.track_width_m * p[0]}, {"track_width_scale", p[0]}};
}

std::vector<PatchEntry> TrackWidthEffect::patch(const double* p) const {
  return {{"drivers/base.yaml", "odometry.track_width_m", {declared_.odometry.track_width_m * p[0]}}};
}

std::string RegionSlipEffect::description() const {
  char text[160];
  std::snprintf(text, sizeof(text), "the wheels slip inside the box x %.1f..%.1f m, y %.1f..%.1f m of the map",
                box_xyxy_m_[0], box_xyxy_m_[2], box_xyxy_m_[1], box_xyxy_m_[3]);
  return text;
}

void RegionSlipEffect::wheels(const double* p, const Eigen::Vector2d& p_map, double* left_m, double* right_m) const {
  const bool inside = p_map.x() >= box_xyxy_m_[0] && p_map.y() >= box_xyxy_m_[1] && p_map.x() <= box_xyxy_m_[2] &&
                      p_map.y() <= box_xyxy_m_[3];
  if (!inside) return;
  *left_m *= 1.0 - p[0];
  *right_m *= 1.0 - p[0];
}

std::vector<ReportedValue> RegionSlipEffect::report(const double* p) const {
  return {{"slip_ratio", p[0]},     {"box_x_min_m", box_xyxy_m_[0]}, {"box_y_min_m", box_xyxy_m_[1]},
          {"box_x_max_m", box_xyxy_m_[2]}, {"box_y_max_m", box_xyxy_m_[3]}};
}

// No process applies a slip map to the odometry: the region goes to the calibrator's
// section (the box is in the map frame of the calibrated log).
std::vector<PatchEntry> RegionSlipEffect::patch(const double* p) const {
  return {{kCalibratorOnly, "region_slip.slip_ratio", {p[0]}},
          {kCalibratorOnly, "region_slip.box_xyxy_m", {box_xyxy_m_[0], box_xyxy_m_[1], box_xyxy_m_[2], box_xyxy_m_[3]}}};
}

}  // namespace cairn::calib
