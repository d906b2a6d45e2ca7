#pragma once

#include <chrono>
#include <functional>
#include <thread>

#include "control/monotonic_clock.h"

namespace cairn::procman::testing {

inline double now() { return monotonicSeconds(); }

// Calls tick(now) until done() or timeout_s; returns done(). Child processes change
// state asynchronously, so the loop yields briefly between polls.
inline bool tickUntil(const std::function<void(double)>& tick, const std::function<bool()>& done, double timeout_s) {
  const double deadline = now() + timeout_s;
  while (!done()) {
    if (now() > deadline) return false;
    tick(now());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace cairn::procman::testing
