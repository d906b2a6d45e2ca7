#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>

namespace cairn {

// Message time is int64 microseconds (LCM's utime); computations use double seconds.
using Utime = int64_t;

constexpr double utimeToSeconds(Utime utime) { return static_cast<double>(utime) * 1e-6; }
inline Utime secondsToUtime(double seconds) { return static_cast<Utime>(std::llround(seconds * 1e6)); }

// Wall-clock time in utime, as LCM tools and loggers use it.
inline Utime wallUtime() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace cairn
