#pragma once

#include <algorithm>
#include <deque>
#include <utility>

#include "core/time.h"
#include "sensors/scan_preprocessing.h"

namespace cairn::sensors {

// Lidar sweeps (any message with `utime` and per-beam `time_offset_s`) held, in order, until
// the odometry covers their last beam, or until scans stamped more than `wait_s` after that
// beam have arrived (odometry that lags or is missing: scan time decides how long a sweep
// waits). Keeps the odometry poses they are de-skewed with, trimmed to what the waiting
// sweeps can still need.
template <class Sweep>
class SweepQueue {
 public:
  explicit SweepQueue(double wait_s) : wait_(secondsToUtime(wait_s)) {}

  static Utime sweepEnd(const Sweep& sweep) {
    float last = 0.0f;
    for (float t : sweep.time_offset_s) last = std::max(last, t);
    return sweep.utime + secondsToUtime(last);
  }

  PoseSource& poses() { return poses_; }
  const PoseSource& poses() const { return poses_; }
  bool empty() const { return sweeps_.empty(); }
  void push(Sweep sweep) { sweeps_.push_back(std::move(sweep)); }

  // Hands the ready sweeps (every one with `all`) to handle(const Sweep&), oldest first.
  template <class Handle>
  void release(bool all, Handle&& handle) {
    while (!sweeps_.empty()) {
      const Utime end = sweepEnd(sweeps_.front());
      const bool covered = !poses_.empty() && poses_.newest() >= end;
      const bool scans_moved_on = sweeps_.back().utime > end + wait_;
      if (!(all || covered || scans_moved_on)) break;
      const Sweep front = std::move(sweeps_.front());
      sweeps_.pop_front();
      handle(front);
    }
    if (!sweeps_.empty()) {
      poses_.trimBefore(sweeps_.front().utime - secondsToUtime(1.0));
    } else if (!poses_.empty()) {
      poses_.trimBefore(poses_.newest() - secondsToUtime(1.0));
    }
  }

 private:
  Utime wait_;
  PoseSource poses_;
  std::deque<Sweep> sweeps_;
};

}  // namespace cairn::sensors
