#pragma once

#include <chrono>

namespace cairn::procman {

// Seconds on the steady clock: what process supervision times (timeouts, back-off,
// uptime) are measured in, unaffected by wall-clock jumps.
inline double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace cairn::procman
