#pragma once

// Reads the relations files of Kuemmerle et al. 2009 ("On measuring the accuracy of SLAM
// algorithms"): one relation per line, "t1 t2 x y z roll pitch yaw" (s, m, rad), where
// (x, y, yaw) is the pose at t2 seen from the robot frame at t1, inv(P1) * P2.

#include <string>
#include <vector>

#include "core/pose2.h"
#include "core/time.h"
#include "io/skips.h"

namespace cairn::io {

struct Relation {
  Utime utime1 = 0;
  Utime utime2 = 0;
  Pose2 T_1_2;
};

struct RelationsReadResult {
  std::vector<Relation> relations;
  Skips skips;  // "bad relation line" (does not parse), "bad relation values" (absurd, plausibility.h)
};

// Throws std::runtime_error naming the file when it cannot be opened.
RelationsReadResult readRelations(const std::string& path);

}  // namespace cairn::io
