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

}  // namespace cairn::bus
