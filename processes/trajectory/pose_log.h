#pragma once

// Reads one pose channel (cairn::pose2_stamped_t or cairn::wheel_odometry_t) of an LCM
// log, and optionally the message stamps of another channel of any cairn type.

#include <string>
#include <vector>

#include "io/skips.h"
#include "io/stamped_pose.h"

namespace cairn::trajectory {

struct PoseLog {
  io::Trajectory poses;         // in stamp order; stamps that go backwards are skipped
  std::vector<Utime> at_stamps;  // message utimes of the --at channel
  std::string pose_type;         // the type the pose channel decoded as
  io::Skips skips;
};

// Throws std::runtime_error naming the file when it cannot be opened.
PoseLog readPoseLog(const std::string& path, const std::string& channel, const std::string& at_channel);

}  // namespace cairn::trajectory
