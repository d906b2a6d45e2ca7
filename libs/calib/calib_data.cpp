#include "calib/calib_data.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace cairn::calib {

void TickAccumulator::add(Utime utime, int64_t left_ticks, int64_t right_ticks, std::vector<WheelSample>* out,
                          int* bad) {
  if (last_left_) {
    const int64_t d_left = left_ticks - *last_left_;
    const int64_t d_right = right_ticks - *last_right_;
    if (utime <= last_utime_ || std::llabs(d_left) > max_jump_ticks_ || std::llabs(d_right) > max_jump_ticks_) {
      ++*bad;
      return;
    }
    const double per_tick = 2.0 * kPi / declared_.ticks_per_revolution;
    left_m_ += static_cast<double>(d_left) * per_tick * declared_.wheel_radius_left_m;
    right_m_ += static_cast<double>(d_right) * per_tick * declared_.wheel_radius_right_m;
  }
  last_left_ = left_ticks;
  last_right_ = right_ticks;
  last_utime_ = utime;
  out->push_back({utime, left_m_, right_m_});
}

void OdometryAccumulator::add(Utime utime, const Pose2& T_odom_base, std::vector<WheelSample>* out, int* bad) {
  if (!std::isfinite(T_odom_base.x()) || !std::isfinite(T_odom_base.y()) || !std::isfinite(T_odom_base.yaw())) {
    ++*bad;
    return;
  }
  if (last_) {
    if (utime <= last_utime_) {
      ++*bad;
      return;
    }
    // The arc that produced the increment: its log gives (distance, 0, dyaw) for a
    // differential base; a sideways part (sensor noise) is dropped.
    const Eigen::Vector3d xi = last_->between(T_odom_base).log();
    const double distance = xi.x();
    const double dyaw = xi.z();
    left_m_ += distance - 0.5 * dyaw * track_width_m_;
    right_m_ += distance + 0.5 * dyaw * track_width_m_;
  }
  last_ = T_odom_base;
  last_utime_ = utime;
  out->push_back({utime, left_m_, right_m_});
}

WheelTrack::WheelTrack(const std::vector<WheelSample>& samples, Utime epoch) {
  points_.reserve(samples.size());
  for (const WheelSample& s : samples) points_.push_back({utimeToSeconds(s.utime - epoch), s.left_m, s.right_m});
}

bool WheelTrack::covers(double t0_s, double t1_s) const {
  return !points_.empty() && points_.front().t_s <= t0_s && points_.back().t_s >= t1_s;
}

size_t WheelTrack::upperBound(double t_s) const {
  const auto it =
      std::upper_bound(points_.begin(), points_.end(), t_s, [](double t, const Point& p) { return t < p.t_s; });
  return static_cast<size_t>(it - points_.begin());
}

WheelTrack::Point WheelTrack::at(double t_s) const {
  if (points_.empty()) return {t_s, 0.0, 0.0};
  const size_t i = upperBound(t_s);
  if (i == 0) return points_.front();
  if (i == points_.size()) return points_.back();
  const Point& a = points_[i - 1];
  const Point& b = points_[i];
  const double u = b.t_s > a.t_s ? (t_s - a.t_s) / (b.t_s - a.t_s) : 0.0;
  return {t_s, a.left_m + u * (b.left_m - a.left_m), a.right_m + u * (b.right_m - a.right_m)};
}

}  // namespace cairn::calib
