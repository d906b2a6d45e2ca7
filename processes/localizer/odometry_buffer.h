#pragma once

#include <deque>
#include <optional>

#include "core/pose2.h"
#include "core/time.h"

namespace cairn::localizer {

// Recent odometry poses, to read T_odom_base at a scan's stamp.
class OdometryBuffer {
 public:
  explicit OdometryBuffer(double max_gap_s, double keep_s = 10.0)
      : max_gap_(secondsToUtime(max_gap_s)), keep_(secondsToUtime(keep_s)) {}
  // False (not stored) for a non-finite pose or a stamp before the newest.
  bool add(Utime utime, const Pose2& T_odom_base);
  // Interpolated between the poses around `utime`; the newest pose if `utime` is at most
  // max_gap after it; nothing otherwise.
  std::optional<Pose2> at(Utime utime) const;

 private:
  Utime max_gap_;
  Utime keep_;
  std::deque<std::pair<Utime, Pose2>> poses_;
};

}  // namespace cairn::localizer
