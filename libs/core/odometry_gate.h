#pragma once

// Odometry that jumps faster than any robot moves is a fault (a corrupt count, a driver
// bug, a hostile message), not motion. The gate rejects such a pose and never makes it the
// base of the next increment, so one bad message cannot throw a mapper or a localizer
// off (1e308 m in 15 ms made the mapper's map allocation throw on every later message, and
// its scan matcher read outside the grid). A real discontinuity, such as a base that
// rebooted and counts from zero again, is followed once kAdoptAfter poses in a row agree
// with each other.

#include <optional>

#include "core/pose2.h"
#include "core/time.h"

namespace cairn {

struct OdometryGateLimits {
  double max_speed_mps = 20.0;       // beyond any ground robot this stack drives
  double max_yaw_rate_radps = 20.0;
  double slack_m = 0.5;              // stamps jitter: allowed on top of speed x time
  double slack_rad = 0.5;
  double max_abs_m = 1e6;            // an odometry frame 1000 km across is corrupt
};

class OdometryGate {
 public:
  static constexpr int kAdoptAfter = 3;
  enum class Verdict { kOk, kJump, kAdopted };

  explicit OdometryGate(OdometryGateLimits limits = {}) : limits_(limits) {}
  Verdict check(Utime stamp, const Pose2& pose);

 private:
  bool plausible(Utime from_stamp, const Pose2& from, Utime stamp, const Pose2& pose) const;

  OdometryGateLimits limits_;
  std::optional<std::pair<Utime, Pose2>> last_;       // the last accepted pose
  std::optional<std::pair<Utime, Pose2>> candidate_;  // the last rejected one, and how many agree
  int candidate_count_ = 0;
};

}  // namespace cairn
