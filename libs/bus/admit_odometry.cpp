#include "bus/admit_odometry.h"

#include <spdlog/spdlog.h>

namespace cairn::bus {

bool admitOdometry(Bus& bus, OdometryGate& gate, const std::string& channel, Utime utime, const Pose2& pose) {
  switch (gate.check(utime, pose)) {
    case OdometryGate::Verdict::kOk:
      return true;
    case OdometryGate::Verdict::kJump:
      bus.countDropped(channel, "odometry jumps faster than a robot moves");
      return false;
    case OdometryGate::Verdict::kAdopted:
      spdlog::warn("{}: odometry jumped and stayed there (a base that restarted?): following it", channel);
      return true;
  }
  return false;
}

}  // namespace cairn::bus
