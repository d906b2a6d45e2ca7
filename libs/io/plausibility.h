#pragma once

// Values no recording or trajectory of a ground robot holds; readers treat a line with
// one as bad (garbage that parsed as a number, e.g. 1e308), so that no tool computes on it.

#include <cmath>
#include <optional>
#include <string>

#include "core/time.h"

namespace cairn::io {

constexpr double kMaxPlausibleCoordinate_m = 1e6;  // 1,000 km from the origin
constexpr double kMaxPlausibleStamp_s = 1e10;      // the year 2286; also keeps stamps in utime's range
constexpr double kMaxPlausibleAngle_rad = 1e3;     // beyond it, wrapping loses all precision

inline bool plausibleCoordinate(double v) { return std::abs(v) <= kMaxPlausibleCoordinate_m; }
inline bool plausibleStamp(double seconds) { return std::abs(seconds) <= kMaxPlausibleStamp_s; }
inline bool plausibleAngle(double rad) { return std::abs(rad) <= kMaxPlausibleAngle_rad; }

}  // namespace cairn::io
