#pragma once

// TUM RGB-D trajectory files: "timestamp tx ty tz qx qy qz qw" per line, '#' comments.
// cairn is planar: z is written as 0 and read back ignored, the heading is the yaw of q.

#include <string>

#include "io/skips.h"
#include "io/stamped_pose.h"

namespace cairn::io {

struct TumReadResult {
  Trajectory trajectory;
  // Lines that do not parse ("bad TUM line"), absurd values or a quaternion that is not
  // a rotation ("bad TUM pose"), stamps off the file's time line ("non-monotonic
  // timestamp", io/time_line.h: one corrupt stamp loses only its own line).
  Skips skips;
};

// Throws std::runtime_error naming the file when it cannot be opened.
TumReadResult readTum(const std::string& path);

// Stamps with microsecond precision, poses with full double precision. Throws
// std::runtime_error naming the file when it cannot be written.
void writeTum(const std::string& path, const Trajectory& trajectory);

}  // namespace cairn::io
