#pragma once

// Effects on the wheel odometry: the wheel radii, the effective track width, and a
// floor region where the wheels slip.

#include "calib/effect.h"

namespace cairn::calib {

// True radius = declared radius * scale, per wheel.
class WheelRadiiEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "wheel_radii"; }
  std::string description() const override { return "left and right wheel radii differ from the declared ones"; }
  std::vector<std::string> parameterNames() const override { return {"scale_left", "scale_right"}; }
  std::vector<double> identity() const override { return {1.0, 1.0}; }
  std::vector<double> priorStddev() const override { return {0.05, 0.05}; }
  void wheels(const double* p, const Eigen::Vector2d& p_map, double* left_m, double* right_m) const override;
  std::vector<ReportedValue> report(const double* p) const override;
  std::vector<PatchEntry> patch(const double* p) const override;
};

// Effective track width = declared * scale (tyre scrub on turns makes it wider).
class TrackWidthEffect : public Effect {
 public:
  using Effect::Effect;
  std::string name() const override { return "track_width"; }
  std::string description() const override { return "the effective track width differs from the declared one"; }
  std::vector<std::string> parameterNames() const override { return {"scale"}; }
  std::vector<double> identity() const override { return {1.0}; }
  std::vector<double> priorStddev() const override { return {0.1}; }
  double trackWidth(const double* p, double track_width_m) const override { return track_width_m * p[0]; }
  std::vector<ReportedValue> report(const double* p) const override;
  std::vector<PatchEntry> patch(const double* p) const override;
};

// Inside an axis-aligned box of the map the base covers (1 - slip_ratio) of the wheel travel.
class RegionSlipEffect : public Effect {
 public:
  RegionSlipEffect(const DeclaredModel& declared, Eigen::Vector4d box_xyxy_m)
      : Effect(declared), box_xyxy_m_(box_xyxy_m) {}
  std::string name() const override { return "region_slip"; }
  std::string description() const override;
  std::vector<std::string> parameterNames() const override { return {"slip_ratio"}; }
  std::vector<double> identity() const override { return {0.0}; }
  std::vector<double> priorStddev() const override { return {0.3}; }
  int freeParameters() const override { return 5; }  // the slip and the box's four edges
  void wheels(const double* p, const Eigen::Vector2d& p_map, double* left_m, double* right_m) const override;
  std::vector<ReportedValue> report(const double* p) const override;
  std::vector<PatchEntry> patch(const double* p) const override;
  const Eigen::Vector4d& box() const { return box_xyxy_m_; }

 private:
  Eigen::Vector4d box_xyxy_m_;
};

}  // namespace cairn::calib
