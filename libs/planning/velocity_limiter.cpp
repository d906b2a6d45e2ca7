#include "planning/velocity_limiter.h"

#include <algorithm>
#include <cmath>

namespace cairn::planning {
namespace {

double step(double last, double wanted, double max_abs, double max_change) {
  const double target = std::clamp(wanted, -max_abs, max_abs);
  return last + std::clamp(target - last, -max_change, max_change);
}

}  // namespace

Twist VelocityLimiter::limit(const Twist& wanted, double dt_s) {
  Twist next;
  if (std::isfinite(wanted.vx_mps) && std::isfinite(wanted.yaw_rate_radps) && dt_s >= 0.0) {
    next.vx_mps = step(last_.vx_mps, wanted.vx_mps, limits_.max_speed_mps, limits_.max_accel_mps2 * dt_s);
    next.yaw_rate_radps =
        step(last_.yaw_rate_radps, wanted.yaw_rate_radps, limits_.max_yaw_rate_radps, limits_.max_yaw_accel_radps2 * dt_s);
  }
  last_ = next;
  return next;
}

}  // namespace cairn::planning
