#pragma once

#include <cmath>

namespace cairn {

constexpr double kPi = 3.14159265358979323846;

// Wraps an angle to [-pi, pi).
inline double wrapAngle(double angle_rad) {
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped < 0.0) wrapped += 2.0 * kPi;
  return wrapped - kPi;
}

// Smallest signed rotation that takes `from` to `to`.
inline double angleDiff(double to_rad, double from_rad) { return wrapAngle(to_rad - from_rad); }

constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace cairn
