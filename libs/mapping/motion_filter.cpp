#include "mapping/motion_filter.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::mapping {

bool MotionFilter::isSimilar(Utime utime, const Pose2& T_local_base) {
  ++num_total_;
  if (has_last_) {
    const Pose2 delta = last_pose_.between(T_local_base);
    const bool similar = utimeToSeconds(utime - last_utime_) <= options_.max_time_s &&
                         delta.translation().norm() <= options_.max_distance_m &&
                         std::abs(delta.yaw()) <= degToRad(options_.max_angle_deg);
    if (similar) return true;
  }
  has_last_ = true;
  last_utime_ = utime;
  last_pose_ = T_local_base;
  ++num_passed_;
  return false;
}

}  // namespace cairn::mapping
