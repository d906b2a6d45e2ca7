#include "calib/deskew.h"

#include <algorithm>

namespace cairn::calib {

bool deskewToMidSweep(LaserScan* scan, const sensors::PoseSource& odometry, const Pose2& T_base_laser,
                      double mid_sweep_s, double time_offset_s) {
  if (scan->time_offset_s.size() != scan->size()) return false;
  LaserScan moved = *scan;
  moved.utime = scan->utime + secondsToUtime(mid_sweep_s - time_offset_s);
  for (float& t : moved.time_offset_s) t = static_cast<float>(t - mid_sweep_s);
  // The whole sweep, before and after its instant, must lie inside the odometry: no extrapolation.
  sensors::DeskewOptions options;
  options.max_extrapolation_s = 0.0;
  Pose2 unused;
  if (!odometry.poseAt(moved.utime, 0.0, &unused)) return false;
  const float min_offset = moved.size() == 0 ? 0.0f : *std::min_element(moved.time_offset_s.begin(), moved.time_offset_s.end());
  if (!odometry.poseAt(moved.utime + secondsToUtime(min_offset), 0.0, &unused)) return false;
  if (sensors::deskewScan(&moved, odometry, T_base_laser, options) != sensors::DeskewResult::kDone) return false;
  *scan = std::move(moved);
  return true;
}

}  // namespace cairn::calib
