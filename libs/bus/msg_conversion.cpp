#include "bus/msg_conversion.h"

#include <algorithm>

namespace cairn::bus {

Pose2 fromMsg(const cairn::pose2_t& msg) { return Pose2(msg.x_m, msg.y_m, msg.yaw_rad); }

cairn::pose2_t toMsg(const Pose2& pose) {
  cairn::pose2_t msg;
  msg.x_m = pose.x();
  msg.y_m = pose.y();
  msg.yaw_rad = pose.yaw();
  return msg;
}

Pose2 fromMsg(const cairn::pose2_stamped_t& msg) { return Pose2(msg.x_m, msg.y_m, msg.yaw_rad); }

cairn::pose2_stamped_t toStampedMsg(Utime utime, const std::string& frame_id, const std::string& child_frame_id,
                                    const Pose2& T_frame_child) {
  cairn::pose2_stamped_t msg;
  msg.utime = utime;
  msg.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.x_m = T_frame_child.x();
  msg.y_m = T_frame_child.y();
  msg.yaw_rad = T_frame_child.yaw();
  std::fill(std::begin(msg.covariance), std::end(msg.covariance), 0.0);
  return msg;
}

bool fromMsg(const cairn::laser_scan_t& msg, LaserScan* scan) {
  const auto n = static_cast<size_t>(std::max(0, msg.num_beams));
  if (msg.ranges_m.size() != n || msg.angles_rad.size() != n || msg.time_offset_s.size() != n) return false;
  scan->utime = msg.utime;
  scan->range_min_m = msg.range_min_m;
  scan->range_max_m = msg.range_max_m;
  scan->scan_period_s = msg.scan_period_s;
  scan->ranges_m = msg.ranges_m;
  scan->angles_rad = msg.angles_rad;
  scan->time_offset_s = msg.time_offset_s;
  scan->intensities = msg.intensities;
  return true;
}

cairn::laser_scan_t toMsg(const LaserScan& scan, const std::string& frame_id) {
  cairn::laser_scan_t msg;
  msg.utime = scan.utime;
  msg.frame_id = frame_id;
  msg.range_min_m = scan.range_min_m;
  msg.range_max_m = scan.range_max_m;
  msg.scan_period_s = scan.scan_period_s;
  msg.num_beams = static_cast<int32_t>(scan.size());
  msg.ranges_m = scan.ranges_m;
  msg.angles_rad = scan.angles_rad;
  msg.time_offset_s = scan.time_offset_s;
  msg.intensities = scan.intensities;
  msg.intensities.resize(scan.size(), 0.0f);
  return msg;
}

}  // namespace cairn::bus
