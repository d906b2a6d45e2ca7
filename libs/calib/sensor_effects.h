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
  // The lidar driver stamps scans at reception minus latency_correction_s: late stamps
  // need a larger correction.
  std::vector<PatchEntry> patch(const double* p) const override {
    return {{"drivers/lidar.yaml", "driver.latency_correction_s", {declared_.lidar_latency_correction_s + p[0]}}};
  }
};

// Ranges read `scale` times the true range: SLAM builds a world scaled by it and sees every
// translation scaled. Against wheel odometry this is the same signal as a common scale of
// both wheel radii; the selection takes the one-parameter explanation when both fit.
class RangeScaleEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "range_scale"; }
  std::string description() const override { return "the lidar's ranges are scaled (SLAM's world is scaled by it)"; }
  std::vector<std::string> parameterNames() const override { return {"scale"}; }
  std::vector<double> identity() const override { return {1.0}; }
  std::vector<double> priorStddev() const override { return {0.05}; }
  Pose2 slamIncrement(const double* p, const Pose2& T) const override { return Pose2(p[0] * T.x(), p[0] * T.y(), T.yaw()); }
  std::vector<ReportedValue> report(const double* p) const override { return {{"range_scale", p[0]}}; }
  // The log's ranges were (raw - b0) / s0 and read scale * true: raw = s0 * scale * true + b0.
  std::vector<PatchEntry> patch(const double* p) const override {
    return {{"drivers/lidar.yaml", "revolution.range_scale", {declared_.lidar_range_scale * p[0]}}};
  }
};

// Ranges read `bias_m` long. SLAM stays self-consistent along a wall seen from one side,
// but a wall seen at changing incidence moves by bias * cos(incidence): revisits disagree.
class RangeBiasEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "range_bias"; }
  std::string description() const override { return "the lidar's ranges read long or short by a constant"; }
  std::vector<std::string> parameterNames() const override { return {"bias_m"}; }
  std::vector<double> identity() const override { return {0.0}; }
  std::vector<double> priorStddev() const override { return {0.1}; }
  bool scanOnly() const override { return true; }
  std::vector<ReportedValue> report(const double* p) const override { return {{"range_bias_m", p[0]}}; }
  std::vector<PatchEntry> patch(const double* p) const override {
    return {{"drivers/lidar.yaml", "revolution.range_bias_m",
             {declared_.lidar_range_scale * p[0] + declared_.lidar_range_bias_m}}};
  }
};

// A lidar whose scans carry no beam times captures its beams one after another, first to
// last, over sweep_s (negative: last to first): each scan is bent by the motion during its
// sweep, by a different amount every scan. Seen only on the scans (scan_effects.h); no
// process of the stack de-skews a scan without beam times, so it is reported, and the
// calibrator's own SLAM reruns and --apply use it.
class LidarSweepEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "lidar_sweep"; }
  std::string description() const override {
    return "the lidar captures its beams one after another over a sweep its scans give no times for";
  }
  std::vector<std::string> parameterNames() const override { return {"sweep_s"}; }
  std::vector<double> identity() const override { return {0.0}; }
  std::vector<double> priorStddev() const override { return {0.1}; }
  bool scanOnly() const override { return true; }
  std::vector<ReportedValue> report(const double* p) const override { return {{"lidar_sweep_s", p[0]}}; }
  std::vector<PatchEntry> patch(const double* p) const override { return {{kCalibratorOnly, "lidar_sweep.sweep_s", {p[0]}}}; }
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
    return {{"fusion.yaml", "imu.gyro_bias_radps", {p[0]}}, {"fusion.yaml", "imu.gyro_scale", {p[1]}}};
  }
};

}  // namespace cairn::calib
