#pragma once

// Effects on the lidar and the gyro: the lidar mounting, the lidar-to-odometry time
// offset, and gyro bias and scale.

#include "calib/effect.h"

namespace cairn::calib {

// True T_base_laser = declared T_base_laser * offset(x, y, yaw). SLAM then tracks a frame
// C = T_decl * offset * T_decl^-1 away from the true base, so it sees C^-1 * dT * C.
class LidarMountEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "lidar_mount"; }
  std::string description() const override { return "the lidar sits off its declared position or heading"; }
  std::vector<std::string> parameterNames() const override { return {"offset_x_m", "offset_y_m", "offset_yaw_rad"}; }
  std::vector<double> identity() const override { return {0.0, 0.0, 0.0}; }
  std::vector<double> priorStddev() const override { return {0.2, 0.2, 0.2}; }
  Pose2 slamIncrement(const double* p, const Pose2& T_base_increment) const override;
  std::vector<ReportedValue> report(const double* p) const override;
  std::vector<PatchEntry> patch(const double* p) const override;
  Pose2 trueMount(const double* p) const { return declared_.T_base_laser * Pose2(p[0], p[1], p[2]); }
};

// Scan stamps run `offset_s` behind the odometry stamps of the same instant (beyond the
// mid-sweep delay every sweeping lidar has, which the data loader already removes).
class TimeOffsetEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "lidar_time_offset"; }
  std::string description() const override { return "lidar and odometry stamps are offset in time"; }
  std::vector<std::string> parameterNames() const override { return {"offset_s"}; }
  std::vector<double> identity() const override { return {0.0}; }
  std::vector<double> priorStddev() const override { return {0.2}; }
  double odometryTime(const double* p, double t_scan_s) const override { return t_scan_s - p[0]; }
  std::vector<ReportedValue> report(const double* p) const override { return {{"lidar_time_offset_s", p[0]}}; }
  std::vector<PatchEntry> patch(const double* p) const override {
    return {{"calibration.yaml", "lidar_time_offset_s", {p[0]}}};
  }
};

// Gyro z reading = scale * true yaw rate + bias.
class GyroEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "gyro_bias_scale"; }
  std::string description() const override { return "the gyro reads with a bias and a scale error"; }
  std::vector<std::string> parameterNames() const override { return {"bias_radps", "scale"}; }
  std::vector<double> identity() const override { return {0.0, 1.0}; }
  std::vector<double> priorStddev() const override { return {0.1, 0.1}; }
  void gyro(const double* p, double* scale, double* bias_radps) const override {
    *bias_radps = p[0];
    *scale = p[1];
  }
  std::vector<ReportedValue> report(const double* p) const override {
    return {{"gyro_bias_radps", p[0]}, {"gyro_scale", p[1]}};
  }
  std::vector<PatchEntry> patch(const double* p) const override {
    return {{"calibration.yaml", "gyro_bias_radps", {p[0]}}, {"calibration.yaml", "gyro_scale", {p[1]}}};
  }
};

}  // namespace cairn::calib
