#pragma once

// Reads what the calibrator needs from an LCM log: wheel travel (from ticks, or from
// odometry poses), gyro yaw rates, ground truth, and the mean in-sweep time of the scans.

#include <string>

#include "calib/calib_data.h"
#include "calibrate_config.h"

namespace cairn::calibrate {

struct LogInput {
  calib::CalibData data;
  double scan_time_shift_s = 0.0;  // mean beam time after the scan stamp
  bool has_beam_times = false;     // some scan gives its beams' capture times
  int scans = 0;
  int bad_messages = 0;            // undecodable or rejected, counted and skipped
  std::string wheel_source;        // "ticks" or "odometry"
};

// Throws std::runtime_error when the log cannot be read or has no wheel data.
LogInput readLogInput(const std::string& path, const ChannelOptions& channels, const std::string& scan_channel,
                      const std::string& odometry_channel, const sensors::DiffDriveParameters& declared);

}  // namespace cairn::calibrate
