#pragma once

// The input log as the stack would have recorded it with the extended model: wheel
// odometry re-integrated under the corrected wheel model (replacing any odometry in the
// log), scan stamps moved by the estimated time offset, everything else unchanged.

#include <string>

#include "io/stamped_pose.h"

namespace cairn::calibrate {

struct RewriteRequest {
  std::string input, output;
  std::string scan_channel, odometry_channel;
  io::Trajectory odometry;   // T_odom_base to publish on odometry_channel
  double scan_shift_s = 0.0; // added to every scan stamp
};

// Returns the number of events written; throws std::runtime_error on I/O failure.
int64_t rewriteLog(const RewriteRequest& request);

}  // namespace cairn::calibrate
