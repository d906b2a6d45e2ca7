#include "calib/model.h"

#include <algorithm>

namespace cairn::calib {

void ModelState::add(std::shared_ptr<const Effect> effect) {
  parameters.push_back(effect->identity());
  effects.push_back(std::move(effect));
}

bool ModelState::has(const std::string& name) const {
  return std::any_of(effects.begin(), effects.end(), [&](const auto& e) { return e->name() == name; });
}

std::vector<std::string> ModelState::names() const {
  std::vector<std::string> out;
  for (const auto& e : effects) out.push_back(e->name());
  return out;
}

std::vector<const double*> ModelState::pointers() const {
  std::vector<const double*> out;
  for (const auto& p : parameters) out.push_back(p.data());
  return out;
}

Predictor::Predictor(const WheelTrack& wheels, std::vector<Eigen::Vector2d> positions, double declared_track_width_m,
                     const GyroTrack* gyro)
    : wheels_(wheels), positions_(std::move(positions)), track_width_m_(declared_track_width_m), gyro_(gyro) {
  positions_.resize(wheels_.points().size(), Eigen::Vector2d::Zero());
}

Pose2 Predictor::slamIncrement(const std::vector<std::shared_ptr<const Effect>>& effects,
                               const std::vector<const double*>& p, double t0_s, double t1_s) const {
  for (size_t k = 0; k < effects.size(); ++k) {
    t0_s = effects[k]->odometryTime(p[k], t0_s);
    t1_s = effects[k]->odometryTime(p[k], t1_s);
  }
  double track_width_m = track_width_m_;
  for (size_t k = 0; k < effects.size(); ++k) track_width_m = effects[k]->trackWidth(p[k], track_width_m);

  const auto& points = wheels_.points();
  Pose2 T;
  WheelTrack::Point last = wheels_.at(t0_s);
  auto step = [&](const WheelTrack::Point& next, const Eigen::Vector2d& p_map) {
    double left_m = next.left_m - last.left_m;
    double right_m = next.right_m - last.right_m;
    for (size_t k = 0; k < effects.size(); ++k) effects[k]->wheels(p[k], p_map, &left_m, &right_m);
    T = T * Pose2::exp(Eigen::Vector3d(0.5 * (left_m + right_m), 0.0, (right_m - left_m) / track_width_m));
    last = next;
  };
  size_t i = wheels_.upperBound(t0_s);
  for (; i < points.size() && points[i].t_s < t1_s; ++i) step(points[i], positions_[i]);
  step(wheels_.at(t1_s), positions_[std::min(i, positions_.size() - 1)]);

  for (size_t k = 0; k < effects.size(); ++k) T = effects[k]->slamIncrement(p[k], T);
  return T;
}

double Predictor::measuredGyro(const std::vector<std::shared_ptr<const Effect>>& effects,
                               const std::vector<const double*>& p, double t0_s, double t1_s) const {
  if (!gyro_) return 0.0;
  for (size_t k = 0; k < effects.size(); ++k) {
    t0_s = effects[k]->odometryTime(p[k], t0_s);
    t1_s = effects[k]->odometryTime(p[k], t1_s);
  }
  return gyro_->integral(t0_s, t1_s);
}

double Predictor::gyroIntegral(const std::vector<std::shared_ptr<const Effect>>& effects,
                               const std::vector<const double*>& p, double dyaw_rad, double duration_s) {
  double scale = 1.0, bias = 0.0;
  for (size_t k = 0; k < effects.size(); ++k) effects[k]->gyro(p[k], &scale, &bias);
  return scale * dyaw_rad + bias * duration_s;
}

io::Trajectory deadReckoning(const ModelState& model, const std::vector<WheelSample>& wheels,
                             const std::vector<Eigen::Vector2d>& positions, double declared_track_width_m) {
  const auto p = model.pointers();
  double track_width_m = declared_track_width_m;
  for (size_t k = 0; k < model.effects.size(); ++k) track_width_m = model.effects[k]->trackWidth(p[k], track_width_m);
  io::Trajectory out;
  out.reserve(wheels.size());
  Pose2 T_odom_base;
  for (size_t i = 0; i < wheels.size(); ++i) {
    if (i > 0) {
      double left_m = wheels[i].left_m - wheels[i - 1].left_m;
      double right_m = wheels[i].right_m - wheels[i - 1].right_m;
      const Eigen::Vector2d p_map = i < positions.size() ? positions[i] : Eigen::Vector2d::Zero();
      for (size_t k = 0; k < model.effects.size(); ++k) model.effects[k]->wheels(p[k], p_map, &left_m, &right_m);
      T_odom_base = T_odom_base * Pose2::exp(Eigen::Vector3d(0.5 * (left_m + right_m), 0.0, (right_m - left_m) / track_width_m));
    }
    out.push_back({wheels[i].utime, T_odom_base});
  }
  return out;
}

}  // namespace cairn::calib
