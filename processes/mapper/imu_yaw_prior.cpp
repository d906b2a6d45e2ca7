#include "imu_yaw_prior.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cairn::mapper {
namespace {

// Readings kept while no odometry consumes them: 100 s at 200 Hz.
constexpr size_t kMaxRates = 20000;

}  // namespace

bool ImuYawPrior::addRate(Utime utime, double yaw_rate_radps) {
  if (!std::isfinite(yaw_rate_radps) || (!rates_.empty() && utime <= rates_.back().first)) return false;
  rates_.emplace_back(utime, (yaw_rate_radps - options_.gyro_bias_radps) / options_.gyro_scale);
  if (rates_.size() > kMaxRates) rates_.pop_front();
  return true;
}

std::optional<double> ImuYawPrior::integrate(Utime t0, Utime t1) const {
  const Utime gap = secondsToUtime(options_.max_gap_s);
  const auto by_stamp = [](const std::pair<Utime, double>& r, Utime t) { return r.first < t; };
  const auto begin = std::lower_bound(rates_.begin(), rates_.end(), t0 - gap, by_stamp);
  const auto end = std::lower_bound(begin, rates_.end(), t1 + gap + 1, by_stamp);
  if (begin == end || begin->first > t0 + gap || std::prev(end)->first < t1 - gap) return std::nullopt;
  for (auto it = std::next(begin); it != end; ++it) {
    if (it->first - std::prev(it)->first > gap) return std::nullopt;
  }
  // The rate between readings linear, beyond the first and last one held.
  const auto rate_at = [&](Utime t) {
    const auto after = std::lower_bound(begin, end, t, by_stamp);
    if (after == end) return std::prev(end)->second;
    if (after == begin || after->first == t) return after->second;
    const auto before = std::prev(after);
    const double f = static_cast<double>(t - before->first) / static_cast<double>(after->first - before->first);
    return before->second + f * (after->second - before->second);
  };
  std::vector<std::pair<Utime, double>> points{{t0, rate_at(t0)}};
  for (auto it = begin; it != end; ++it) {
    if (it->first > t0 && it->first < t1) points.push_back(*it);
  }
  points.emplace_back(t1, rate_at(t1));
  double yaw = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    yaw += 0.5 * (points[i - 1].second + points[i].second) * utimeToSeconds(points[i].first - points[i - 1].first);
  }
  return yaw;
}

Pose2 ImuYawPrior::apply(Utime utime, const Pose2& T_odom_base) {
  if (!last_in_) {
    last_out_ = T_odom_base;
  } else {
    const Pose2 step = last_in_->second.between(T_odom_base);
    const std::optional<double> turned = integrate(last_in_->first, utime);
    if (turned) {
      ++steps_from_gyro_;
    } else {
      ++steps_from_odometry_;
    }
    last_out_ = last_out_ * Pose2(step.x(), step.y(), turned.value_or(step.yaw()));
  }
  last_in_ = {utime, T_odom_base};
  // Readings before this step are done with (one kept: the rate at the next step's start).
  const Utime keep_from = utime - secondsToUtime(options_.max_gap_s);
  while (rates_.size() >= 2 && rates_[1].first <= keep_from) rates_.pop_front();
  return last_out_;
}

}  // namespace cairn::mapper
