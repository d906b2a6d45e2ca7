#include "drivers/pwm_map.h"

#include <algorithm>
#include <cmath>

#include "drivers/base_protocol.h"

namespace cairn::drivers {

double PwmMap::speedOf(int duty) const {
  const int magnitude = std::min(std::abs(duty), static_cast<int>(base::kFullDuty));
  if (magnitude <= options_.deadband) return 0.0;
  const double v = options_.speed_at_full_mps * (magnitude - options_.deadband) / (base::kFullDuty - options_.deadband);
  return duty < 0 ? -v : v;
}

int16_t PwmMap::dutyOf(double speed_mps) const {
  if (!std::isfinite(speed_mps) || std::abs(speed_mps) < 1e-6) return 0;
  const double fraction = std::min(std::abs(speed_mps) / options_.speed_at_full_mps, 1.0);
  const long magnitude = std::lround(options_.deadband + fraction * (base::kFullDuty - options_.deadband));
  return static_cast<int16_t>(speed_mps < 0 ? -magnitude : magnitude);
}

}  // namespace cairn::drivers
