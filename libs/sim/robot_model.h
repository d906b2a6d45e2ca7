#pragma once

// Base kinematics: a differential drive, or a tracked (skid-steer) base driven by PWM
// with a linear PWM-to-speed map, slip that grows with the turn rate, and an expanded
// effective track width (the bicycle-style model of outdoor tracked robots).

#include <string>

#include "core/options.h"
#include "sim/effects.h"

namespace cairn::sim {

struct TrackedOptions {
  double pwm_gain_mps = 0.0032;     // v = gain * |P| + offset above the dead band
  double pwm_offset_mps = -0.4045;  // the dead band is |P| < -offset / gain
  double max_pwm = 255.0;
  double slip_base = 0.02;          // slip ratio when driving straight
  double slip_per_yaw_rate = 0.05;  // extra slip per rad/s of turn rate
  double icr_expansion = 1.3;       // effective track width / geometric track width
  template <class V> void visit(V& v) {
    v("pwm_gain_mps", pwm_gain_mps, options::Range(1e-6, 1.0));
    v("pwm_offset_mps", pwm_offset_mps, options::Range(-10.0, 0.0));
    v("max_pwm", max_pwm, options::Range(1.0, 1e6));
    v("slip_base", slip_base, options::Range(0.0, 0.9));
    v("slip_per_yaw_rate", slip_per_yaw_rate, options::Range(0.0, 1.0));
    v("icr_expansion", icr_expansion, options::Range(1.0, 3.0));
  }
};

struct RobotOptions {
  std::string model = "differential";
  double wheel_radius_m = 0.077;
  double track_width_m = 0.33;
  int ticks_per_revolution = 2000;
  double footprint_radius_m = 0.2;
  double max_speed_mps = 1.0;
  double max_yaw_rate_radps = 2.0;
  double max_accel_mps2 = 1.0;
  double max_yaw_accel_radps2 = 4.0;
  TrackedOptions tracked;
  template <class V> void visit(V& v) {
    v("model", model, options::OneOf{"differential", "tracked"});
    v("wheel_radius_m", wheel_radius_m, options::Range(0.005, 2.0));
    v("track_width_m", track_width_m, options::Range(0.02, 5.0));
    v("ticks_per_revolution", ticks_per_revolution, options::Range(1, 1 << 24));
    v("footprint_radius_m", footprint_radius_m, options::Range(0.0, 5.0));
    v("max_speed_mps", max_speed_mps, options::Range(0.0, 20.0));
    v("max_yaw_rate_radps", max_yaw_rate_radps, options::Range(0.0, 20.0));
    v("max_accel_mps2", max_accel_mps2, options::Range(1e-3, 50.0));
    v("max_yaw_accel_radps2", max_yaw_accel_radps2, options::Range(1e-3, 100.0));
    v("tracked", tracked);
  }
};

// Track speed from PWM for the linear map with dead band, and its inverse.
double pwmToSpeed(const TrackedOptions& options, double pwm, double gain_scale = 1.0);
double speedToPwm(const TrackedOptions& options, double speed_mps);

// The velocity actually achieved and the wheel rotation the encoders see.
struct BaseMotion {
  double vx_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double left_wheel_radps = 0.0;
  double right_wheel_radps = 0.0;
  double left_pwm = 0.0;  // normalised to -1..1 (0 for a differential base)
  double right_pwm = 0.0;
};

class RobotModel {
 public:
  RobotModel(RobotOptions options, EffectsOptions effects);

  // Moves the commanded body velocity toward (vx, yaw_rate) within the limits over
  // dt, and returns what the base really does at position (x, y).
  BaseMotion step(double vx_cmd, double yaw_rate_cmd, double dt, double x, double y);
  void stop() { vx_ = yaw_rate_ = 0.0; }
  const RobotOptions& options() const { return options_; }

 private:
  BaseMotion differential(double x, double y) const;
  BaseMotion tracked(double x, double y) const;

  RobotOptions options_;
  EffectsOptions effects_;
  double vx_ = 0.0;        // commanded body velocity after limits
  double yaw_rate_ = 0.0;
};

}  // namespace cairn::sim
