#pragma once

// The input log as the stack would have recorded it with the extended model: wheel
// odometry re-integrated under the corrected wheel model (replacing any odometry in the
// log), scan stamps moved by the estimated time offset, everything else unchanged. With
// `deskew`, every sweep is moved to its mid-sweep instant with that odometry (calib/deskew.h).

#include <string>
#include <vector>

#include "core/laser_scan.h"
#include "core/pose2.h"
#include "io/stamped_pose.h"

namespace cairn::calibrate {

struct RewriteRequest {
  std::string input, output;
  std::string scan_channel, odometry_channel;
  io::Trajectory odometry;   // T_odom_base to publish on odometry_channel
  double scan_shift_s = 0.0; // added to every scan stamp
  // De-skew: beam i of a scan stamped t was captured at odometry time
  // t + scan_shift_s + time_offset_s[i] - mid_sweep_s; the scan is re-expressed at
  // t + scan_shift_s with `odometry` and the laser at T_base_laser.
  bool deskew = false;
  double mid_sweep_s = 0.0;
  Pose2 T_base_laser;
  // A scan without beam times whose beams were captured first to last over sweep_s (about
  // its mean capture time) is de-skewed as if it carried those times.
  double sweep_s = 0.0;
  // Range calibration for the mapper: every return r becomes (r - range_bias_m) / range_scale.
  double range_scale = 1.0;
  double range_bias_m = 0.0;
  // When not null: every de-skewed scan, stamped back at its original stamp t, with its
  // ranges as recorded (the range calibration undone).
  std::vector<LaserScan>* deskewed_scans = nullptr;
  int deskew_failures = 0;   // scans the odometry does not cover (passed on as they were)
};

// Returns the number of events written; throws std::runtime_error on I/O failure.
int64_t rewriteLog(RewriteRequest& request);

}  // namespace cairn::calibrate
