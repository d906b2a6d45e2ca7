#pragma once

#include <vector>

#include "core/pose2.h"
#include "core/time.h"

namespace cairn::io {

// T_frame_base at one time; a trajectory is a vector of these in time order.
struct StampedPose {
  Utime utime = 0;
  Pose2 pose;
};

using Trajectory = std::vector<StampedPose>;

}  // namespace cairn::io
