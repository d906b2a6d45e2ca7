#pragma once

#include <string>

#include "bus/runtime.h"
#include "mapper_options.h"

namespace cairn::mapper {

// Wires graph SLAM to the bus: odometry and scans in; POSE_MAP (every scan), MAP,
// TRAJECTORY and SLAM_STATUS out. At shutdown it runs the final optimisation, publishes
// the final map and trajectory, and writes `trajectory_out` (TUM, the optimised pose at
// every scan stamp) when it is set.
void attachMapper(bus::Runtime& rt, MapperProcessOptions options, const std::string& trajectory_out);

}  // namespace cairn::mapper
