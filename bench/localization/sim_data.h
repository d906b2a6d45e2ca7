#pragma once

// A simulated run held in memory for the localization benchmarks: every scan with the
// wheel odometry and the ground truth at its stamp, and the world's map.

#include <string>
#include <vector>

#include "core/laser_scan.h"
#include "localization/localization_map.h"

namespace cairn::bench {

struct SimFrame {
  LaserScan scan;
  Pose2 T_odom_base;   // wheel odometry at the scan stamp
  Pose2 T_world_base;  // ground truth at the scan stamp
};

struct SimRun {
  localization::LocalizationMap map;
  Pose2 T_base_laser;
  std::vector<SimFrame> frames;
};

// Runs cairn-sim's simulator in process for duration_s of `sim_config`.
SimRun simulate(const std::string& sim_config, double duration_s, double map_resolution_m = 0.05);

// Distance driven between two frames (ground truth).
double distanceDriven(const SimRun& run, size_t from, size_t to);

}  // namespace cairn::bench
