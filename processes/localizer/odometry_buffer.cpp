#include "odometry_buffer.h"

#include <algorithm>

namespace cairn::localizer {

bool OdometryBuffer::add(Utime utime, const Pose2& T_odom_base) {
  if (!T_odom_base.vector().allFinite()) return false;
  if (!poses_.empty() && utime < poses_.back().first) return false;
  poses_.emplace_back(utime, T_odom_base);
  while (poses_.size() > 2 && poses_.front().first < utime - keep_) poses_.pop_front();
  return true;
}

std::optional<Pose2> OdometryBuffer::at(Utime utime) const {
  if (poses_.empty()) return std::nullopt;
  if (utime >= poses_.back().first) {
    if (utime - poses_.back().first > max_gap_) return std::nullopt;
    return poses_.back().second;
  }
  if (utime < poses_.front().first) {
    if (poses_.front().first - utime > max_gap_) return std::nullopt;
    return poses_.front().second;
  }
  const auto after = std::lower_bound(poses_.begin(), poses_.end(), utime,
                                      [](const auto& entry, Utime t) { return entry.first < t; });
  if (after->first == utime || after == poses_.begin()) return after->second;
  const auto before = std::prev(after);
  if (after->first - before->first > 2 * max_gap_) return std::nullopt;
  const double t = static_cast<double>(utime - before->first) / static_cast<double>(after->first - before->first);
  return Pose2::interpolate(before->second, after->second, t);
}

}  // namespace cairn::localizer
