#pragma once

// cairn-calibrate --apply PATCH: a patch found on one log scored on another log of the
// same robot (calib/transfer.h): SLAM with the declared model and with the patched one,
// the odometry errors of both models against both references, the patch refitted here.

#include <string>

#include "calib/transfer.h"
#include "calibration_loop.h"

namespace cairn::calibrate {

// Throws options::Error for bad configs and std::runtime_error for unreadable input.
calib::TransferReport runApply(const LoopRequest& request, const std::string& patch_path);

}  // namespace cairn::calibrate
