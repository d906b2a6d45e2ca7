#pragma once

// The reference SLAM runs on de-skewed scans. A sweeping lidar captures its beams over
// the sweep; the mapper matches the sweep as if it were taken at one pose, and that pose
// is a blend of the poses during the sweep weighted by where the scene's constraints
// are (on cairn-sim's corridors 16 ms after mid-sweep on average, varying per scan).
// Against such a reference a lidar time offset "explains" part of every turn. Moved to
// one instant with the odometry of the model under test, the sweep is rigid and SLAM's
// pose is the pose at that instant.

#include "core/laser_scan.h"
#include "core/pose2.h"
#include "sensors/scan_preprocessing.h"

namespace cairn::calib {

// Re-expresses every beam in the laser frame at the sweep's odometry time
// utime + mid_sweep_s - time_offset_s (beam i was captured at utime + time_offset_s[i]
// on the scan clock, which runs time_offset_s behind the odometry's), using T_odom_base
// from `odometry`. On success the scan's utime is that odometry time and its time
// offsets are zero; beams the odometry does not cover get no return. Returns false (scan
// unchanged) when the odometry does not cover the sweep's instant.
bool deskewToMidSweep(LaserScan* scan, const sensors::PoseSource& odometry, const Pose2& T_base_laser,
                      double mid_sweep_s, double time_offset_s);

}  // namespace cairn::calib
