#include "pose_log.h"

#include "bus/log_file.h"
#include "bus/msg_conversion.h"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/wheel_odometry_t.hpp"

namespace cairn::trajectory {
namespace {

// Every cairn type starts with int64 utime, right after LCM's 8-byte type fingerprint.
bool messageUtime(const std::vector<uint8_t>& data, Utime* utime) {
  if (data.size() < 16) return false;
  uint64_t value = 0;
  for (int i = 8; i < 16; ++i) value = (value << 8) | data[static_cast<size_t>(i)];
  *utime = static_cast<Utime>(value);
  return true;
}

template <class Msg> bool decodeAs(const std::vector<uint8_t>& data, Msg* msg) { return bus::decodeEvent(data, msg); }

bool decodePose(const std::vector<uint8_t>& data, io::StampedPose* out, std::string* type) {
  cairn::pose2_stamped_t stamped;
  if (decodeAs(data, &stamped)) {
    *out = {stamped.utime, bus::fromMsg(stamped)};
    *type = "cairn.pose2_stamped_t";
    return true;
  }
  cairn::wheel_odometry_t odom;
  if (decodeAs(data, &odom)) {
    *out = {odom.utime, Pose2(odom.x_m, odom.y_m, odom.yaw_rad)};
    *type = "cairn.wheel_odometry_t";
    return true;
  }
  return false;
}

}  // namespace

PoseLog readPoseLog(const std::string& path, const std::string& channel, const std::string& at_channel) {
  PoseLog log;
  bus::LogReader reader(path);
  while (auto event = reader.next()) {
    const std::string where = io::atByte(path, reader.offset());
    if (event->channel == at_channel) {
      Utime utime = 0;
      if (messageUtime(event->data, &utime)) log.at_stamps.push_back(utime);
    }
    if (event->channel != channel) continue;
    io::StampedPose pose;
    if (!decodePose(event->data, &pose, &log.pose_type)) {
      log.skips.add("not a pose2_stamped_t or wheel_odometry_t on " + channel, where);
    } else if (!log.poses.empty() && pose.utime < log.poses.back().utime) {
      log.skips.add("non-monotonic timestamp on " + channel, where);
    } else {
      log.poses.push_back(pose);
    }
  }
  for (const auto& problem : reader.problems()) log.skips.add("damaged log", problem);
  return log;
}

}  // namespace cairn::trajectory
