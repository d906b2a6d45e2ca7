#include "calib/windows.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace cairn::calib {

std::vector<TimedPose> relativeTimes(const io::Trajectory& trajectory, Utime epoch, double scan_time_shift_s) {
  std::vector<TimedPose> out;
  out.reserve(trajectory.size());
  for (const auto& p : trajectory) out.push_back({utimeToSeconds(p.utime - epoch) + scan_time_shift_s, p.pose});
  return out;
}

GyroTrack::GyroTrack(const std::vector<GyroSample>& samples, Utime epoch) {
  for (const GyroSample& s : samples) {
    const double t = utimeToSeconds(s.utime - epoch);
    if (!t_s_.empty() && t <= t_s_.back()) continue;
    const double c = t_s_.empty() ? 0.0 : cumulative_.back() + 0.5 * (rate_.back() + s.yaw_rate_radps) * (t - t_s_.back());
    t_s_.push_back(t);
    rate_.push_back(s.yaw_rate_radps);
    cumulative_.push_back(c);
  }
}

bool GyroTrack::covers(double t0_s, double t1_s) const {
  return t_s_.size() > 1 && t_s_.front() <= t0_s && t_s_.back() >= t1_s;
}

double GyroTrack::cumulativeAt(double t) const {
  const size_t i = static_cast<size_t>(std::upper_bound(t_s_.begin(), t_s_.end(), t) - t_s_.begin());
  if (i == 0) return 0.0;
  if (i == t_s_.size()) return cumulative_.back();
  const double dt = t - t_s_[i - 1];
  const double u = dt / (t_s_[i] - t_s_[i - 1]);
  const double rate = rate_[i - 1] + u * (rate_[i] - rate_[i - 1]);
  return cumulative_[i - 1] + 0.5 * (rate_[i - 1] + rate) * dt;
}

double GyroTrack::integral(double t0_s, double t1_s) const { return cumulativeAt(t1_s) - cumulativeAt(t0_s); }

namespace {

Window makeWindow(const std::vector<TimedPose>& ref, size_t a, size_t b, const GyroTrack* gyro) {
  Window w;
  w.t0_s = ref[a].t_s;
  w.t1_s = ref[b].t_s;
  w.T_map_base0 = ref[a].pose;
  w.reference = ref[a].pose.between(ref[b].pose);
  const size_t mid = (a + b) / 2;
  double first_half = 0.0, second_half = 0.0;
  for (size_t i = a + 1; i <= b; ++i) {
    const double d = (ref[i].pose.translation() - ref[i - 1].pose.translation()).norm();
    (i <= mid ? first_half : second_half) += d;
    w.dyaw_rad += angleDiff(ref[i].pose.yaw(), ref[i - 1].pose.yaw());
  }
  w.path_m = first_half + second_half;
  const double duration = w.t1_s - w.t0_s;
  w.speed_mps = w.path_m / duration;
  w.yaw_rate_radps = w.dyaw_rad / duration;
  const double t_first = ref[mid].t_s - ref[a].t_s, t_second = ref[b].t_s - ref[mid].t_s;
  if (t_first > 0 && t_second > 0) w.accel_mps2 = (second_half / t_second - first_half / t_first) / (0.5 * duration);
  if (gyro && gyro->covers(w.t0_s - 0.5, w.t1_s + 0.5)) {
    w.has_gyro = true;
  }
  return w;
}

}  // namespace

std::vector<Window> makeWindows(const std::vector<TimedPose>& ref, const WheelTrack& wheels, const GyroTrack* gyro,
                                const WindowOptions& options, WindowKind kind) {
  std::vector<Window> out;
  size_t a = 0;
  double path = 0.0;
  for (size_t b = 1; b < ref.size(); ++b) {
    if (ref[b].t_s - ref[b - 1].t_s > options.max_gap_s) {
      a = b;
      path = 0.0;
      continue;
    }
    path += (ref[b].pose.translation() - ref[b - 1].pose.translation()).norm();
    const bool long_enough =
        kind == WindowKind::kDuration ? ref[b].t_s - ref[a].t_s >= options.length_s : path >= options.eval_length_m;
    if (!long_enough) continue;
    // Keep a margin so that a time offset of up to 0.5 s stays inside the wheel track.
    if (wheels.covers(ref[a].t_s - 0.5, ref[b].t_s + 0.5)) {
      Window w = makeWindow(ref, a, b, gyro);
      const bool moved = w.reference.translation().norm() >= options.min_motion_m ||
                         std::abs(w.reference.yaw()) >= options.min_turn_rad;
      if (moved) out.push_back(w);
    }
    a = b;
    path = 0.0;
  }
  return out;
}

std::vector<Eigen::Vector2d> positionsAt(const std::vector<TimedPose>& ref, const WheelTrack& wheels) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(wheels.points().size());
  size_t j = 0;
  for (const auto& point : wheels.points()) {
    while (j + 1 < ref.size() && std::abs(ref[j + 1].t_s - point.t_s) <= std::abs(ref[j].t_s - point.t_s)) ++j;
    out.push_back(ref.empty() ? Eigen::Vector2d::Zero() : ref[j].pose.translation());
  }
  return out;
}

}  // namespace cairn::calib
