#pragma once

// The closed loop: SLAM over the log with the current model (the declared one first),
// residuals and selection against that reference, the extended model, and SLAM again
// until a pass finds the effects the pass before found.

#include <string>

#include "calib/report.h"

namespace cairn::calibrate {

struct LoopRequest {
  std::string log_path;
  std::string config_dir;  // odometry.yaml, mapper.yaml, calibrate.yaml
  std::string work_dir;    // rewritten logs and SLAM runs
  std::string mapper_executable;
  // A shortcut: a SLAM trajectory (TUM, T_map_base of the declared base frame at the scan
  // stamps) that cairn-mapper already made from this log with the declared configs. One
  // pass against it; SLAM is not rerun with the fitted model.
  std::string reference_path;
  bool keep_work = false;
};

// Throws options::Error for bad configs and std::runtime_error for unreadable input.
calib::LoopReport runLoop(const LoopRequest& request);

}  // namespace cairn::calibrate
