#include "core/odometry_gate.h"

#include <cmath>

#include "core/angles.h"

namespace cairn {

bool OdometryGate::plausible(Utime from_stamp, const Pose2& from, Utime stamp, const Pose2& pose) const {
  const double dt = std::abs(utimeToSeconds(stamp - from_stamp));
  const double distance = (pose.translation() - from.translation()).norm();
  const double turn = std::abs(angleDiff(pose.yaw(), from.yaw()));
  return distance <= limits_.max_speed_mps * dt + limits_.slack_m && turn <= limits_.max_yaw_rate_radps * dt + limits_.slack_rad;
}

OdometryGate::Verdict OdometryGate::check(Utime stamp, const Pose2& pose) {
  const Eigen::Vector2d p = pose.translation();
  if (!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(pose.yaw())) ||
      std::abs(p.x()) > limits_.max_abs_m || std::abs(p.y()) > limits_.max_abs_m) {
    return Verdict::kJump;  // never adoptable
  }
  if (!last_ || plausible(last_->first, last_->second, stamp, pose)) {
    last_ = {stamp, pose};
    candidate_count_ = 0;
    return Verdict::kOk;
  }
  const bool agrees = candidate_count_ > 0 && plausible(candidate_->first, candidate_->second, stamp, pose);
  candidate_count_ = agrees ? candidate_count_ + 1 : 1;
  candidate_ = {stamp, pose};
  if (candidate_count_ < kAdoptAfter) return Verdict::kJump;
  last_ = candidate_;
  candidate_count_ = 0;
  return Verdict::kAdopted;
}

}  // namespace cairn
