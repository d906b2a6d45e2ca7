#pragma once

// The duty-to-wheel-speed map of a motor base (BASE_PROTOCOL.md, "Duty <-> speed"):
// a dead band, then linear up to speed_at_full_mps at full duty. Shared by the driver
// (speed -> duty) and the emulator (duty -> speed).

#include <cstdint>

#include "core/options.h"

namespace cairn::drivers {

struct PwmMapOptions {
  int deadband = 40;               // duty (1/1000) below which the wheel does not turn
  double speed_at_full_mps = 1.2;  // wheel surface speed at duty 1000
  template <class V> void visit(V& v) {
    v("deadband", deadband, options::Range(0, 900));
    v("speed_at_full_mps", speed_at_full_mps, options::Range(0.01, 20.0));
  }
};

class PwmMap {
 public:
  explicit PwmMap(PwmMapOptions options) : options_(options) {}
  double speedOf(int duty) const;
  // The duty that gives `speed_mps`, clamped to full duty; 0 for a (near) zero speed.
  int16_t dutyOf(double speed_mps) const;
  double maxSpeed() const { return options_.speed_at_full_mps; }

 private:
  PwmMapOptions options_;
};

}  // namespace cairn::drivers
