#include "localization/localizer.h"

#include <cmath>

namespace cairn::localization {

const char* toString(LocalizerState state) {
  switch (state) {
    case LocalizerState::kUninitialized: return "uninitialized";
    case LocalizerState::kGlobal: return "global";
    case LocalizerState::kTracking: return "tracking";
    case LocalizerState::kLost: return "lost";
  }
  return "unknown";
}

bool admitScan(const ScanBeams& scan, LocalizerStatus* status, LocalizationEstimate* estimate) {
  ++status->num_scans;
  if (status->state == LocalizerState::kUninitialized) return false;
  if (!scan.empty()) return true;
  ++status->num_bad_scans;
  status->last_problem = "scan has no valid beams";
  estimate->stale = true;
  return false;
}

bool UpdateGate::due(const Pose2& T_odom_last, const Pose2& T_odom_now) const {
  const Pose2 delta = T_odom_last.between(T_odom_now);
  return delta.translation().norm() >= min_distance_m || std::abs(delta.yaw()) >= min_angle_rad;
}

bool checkInitialPose(const Pose2& T_map_base, const Eigen::Matrix3d& covariance, bool free_at_pose,
                      std::string* problem) {
  if (!T_map_base.vector().allFinite() || !covariance.allFinite()) {
    *problem = "initial pose rejected: not finite";
    return false;
  }
  if (covariance.diagonal().minCoeff() < 0.0) {
    *problem = "initial pose rejected: negative variance";
    return false;
  }
  if (!free_at_pose) {
    *problem = "initial pose rejected: not in the map's free space";
    return false;
  }
  return true;
}

}  // namespace cairn::localization
