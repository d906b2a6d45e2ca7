#include "markers/pose_gate.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::markers {

bool PoseGate::near(const Pose2& a, Utime ta, const Pose2& b, Utime tb) const {
  const double dt = std::abs(utimeToSeconds(tb - ta));
  return (a.translation() - b.translation()).norm() <= options_.max_speed_mps * dt + options_.margin_m &&
         std::abs(angleDiff(a.yaw(), b.yaw())) <= options_.max_turn_rate_radps * dt + options_.margin_rad;
}

bool PoseGate::accept(Utime utime, const Pose2& pose) {
  if (!last_ || near(*last_, last_utime_, pose, utime)) {
    last_ = pose;
    last_utime_ = utime;
    candidate_.reset();
    candidate_count_ = 0;
    return true;
  }
  if (candidate_ && near(*candidate_, candidate_utime_, pose, utime)) {
    ++candidate_count_;
  } else {
    candidate_count_ = 1;
  }
  candidate_ = pose;
  candidate_utime_ = utime;
  if (candidate_count_ >= options_.reacquire_after) {
    last_ = pose;
    last_utime_ = utime;
    candidate_.reset();
    candidate_count_ = 0;
    return true;
  }
  ++rejected_;
  return false;
}

}  // namespace cairn::markers
