#pragma once

#include <cmath>

namespace cairn::io {

// Rotation about z of the unit quaternion (x, y, z, w): the planar heading.
inline double yawFromQuaternion(double x, double y, double z, double w) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

}  // namespace cairn::io
