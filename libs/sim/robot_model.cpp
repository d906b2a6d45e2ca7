#include "sim/robot_model.h"

#include <algorithm>
#include <cmath>

namespace cairn::sim {
namespace {

double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

double pwmToSpeed(const TrackedOptions& options, double pwm, double gain_scale) {
  const double magnitude = std::max(0.0, options.pwm_gain_mps * gain_scale * std::abs(pwm) + options.pwm_offset_mps);
  return std::copysign(magnitude, pwm);
}

double speedToPwm(const TrackedOptions& options, double speed_mps) {
  if (speed_mps == 0.0) return 0.0;
  const double pwm = (std::abs(speed_mps) - options.pwm_offset_mps) / options.pwm_gain_mps;
  return std::copysign(std::min(pwm, options.max_pwm), speed_mps);
}

RobotModel::RobotModel(RobotOptions options, EffectsOptions effects)
    : options_(std::move(options)), effects_(std::move(effects)) {}

BaseMotion RobotModel::step(double vx_cmd, double yaw_rate_cmd, double dt, double x, double y) {
  vx_cmd = std::clamp(vx_cmd, -options_.max_speed_mps, options_.max_speed_mps);
  yaw_rate_cmd = std::clamp(yaw_rate_cmd, -options_.max_yaw_rate_radps, options_.max_yaw_rate_radps);
  vx_ = approach(vx_, vx_cmd, options_.max_accel_mps2 * dt);
  yaw_rate_ = approach(yaw_rate_, yaw_rate_cmd, options_.max_yaw_accel_radps2 * dt);
  return options_.model == "tracked" ? tracked(x, y) : differential(x, y);
}

BaseMotion RobotModel::differential(double x, double y) const {
  // The base controller turns the body command into wheel speeds with the nominal model.
  const double r = options_.wheel_radius_m;
  const double b = options_.track_width_m;
  BaseMotion motion;
  motion.left_wheel_radps = (vx_ - 0.5 * b * yaw_rate_) / r;
  motion.right_wheel_radps = (vx_ + 0.5 * b * yaw_rate_) / r;
  // The ground responds with the true radii, track width and slip.
  const double keep = 1.0 - effects_.slipAt(x, y);
  const double v_left = motion.left_wheel_radps * r * effects_.wheel_radius_scale_left * keep;
  const double v_right = motion.right_wheel_radps * r * effects_.wheel_radius_scale_right * keep;
  motion.vx_mps = 0.5 * (v_left + v_right);
  motion.yaw_rate_radps = (v_right - v_left) / (b * effects_.track_width_scale);
  return motion;
}

BaseMotion RobotModel::tracked(double x, double y) const {
  const TrackedOptions& t = options_.tracked;
  const double b = options_.track_width_m;
  // Nominal controller: track speeds for the command on an expanded track width.
  const double left = vx_ - 0.5 * b * t.icr_expansion * yaw_rate_;
  const double right = vx_ + 0.5 * b * t.icr_expansion * yaw_rate_;
  BaseMotion motion;
  const double left_pwm = speedToPwm(t, left);
  const double right_pwm = speedToPwm(t, right);
  motion.left_pwm = left_pwm / t.max_pwm;
  motion.right_pwm = right_pwm / t.max_pwm;
  // Sprocket speed from the true motor map; the encoders sit on the sprockets.
  const double left_track = pwmToSpeed(t, left_pwm, effects_.pwm_gain_scale);
  const double right_track = pwmToSpeed(t, right_pwm, effects_.pwm_gain_scale);
  motion.left_wheel_radps = left_track / options_.wheel_radius_m;
  motion.right_wheel_radps = right_track / options_.wheel_radius_m;
  const double slip = std::min(0.95, t.slip_base + t.slip_per_yaw_rate * std::abs(yaw_rate_) + effects_.slipAt(x, y));
  const double v_left = left_track * effects_.wheel_radius_scale_left * (1.0 - slip);
  const double v_right = right_track * effects_.wheel_radius_scale_right * (1.0 - slip);
  motion.vx_mps = 0.5 * (v_left + v_right);
  motion.yaw_rate_radps = (v_right - v_left) / (b * t.icr_expansion * effects_.track_width_scale);
  return motion;
}

}  // namespace cairn::sim
