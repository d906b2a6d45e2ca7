#pragma once

#include "core/options.h"

namespace cairn::planning {

struct Twist {
  double vx_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

struct VelocityLimits {
  double max_speed_mps = 0.5;
  double max_yaw_rate_radps = 1.5;
  double max_accel_mps2 = 0.8;
  double max_yaw_accel_radps2 = 3.0;
  template <class V> void visit(V& v) {
    v("max_speed_mps", max_speed_mps, options::Range(0.01, 10.0));
    v("max_yaw_rate_radps", max_yaw_rate_radps, options::Range(0.01, 10.0));
    v("max_accel_mps2", max_accel_mps2, options::Range(0.01, 100.0));
    v("max_yaw_accel_radps2", max_yaw_accel_radps2, options::Range(0.01, 100.0));
  }
};

// Clamps speed and yaw rate, and their change per step, to the limits. Not finite
// commands become a stop.
class VelocityLimiter {
 public:
  explicit VelocityLimiter(const VelocityLimits& limits) : limits_(limits) {}
  Twist limit(const Twist& wanted, double dt_s);
  // Forgets the last command, e.g. after a stop that was not commanded through here.
  void reset() { last_ = Twist{}; }
  const Twist& last() const { return last_; }

 private:
  VelocityLimits limits_;
  Twist last_;
};

}  // namespace cairn::planning
