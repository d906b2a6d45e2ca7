#include "control/restart_policy.h"

#include <algorithm>
#include <cmath>

namespace cairn::procman {

RestartTracker::Decision RestartTracker::onExit(RestartPolicy policy, int exit_code, double run_s, double now_s) {
  const bool failed = exit_code != 0;
  if (policy == RestartPolicy::kNever || (policy == RestartPolicy::kOnFailure && !failed)) return Decision::kStayDown;
  if (exit_code == kConfigurationErrorExitCode) return Decision::kConfigurationError;
  if (run_s >= options_.healthy_after_s) consecutive_ = 0;
  if (failed) {
    failures_s_.push_back(now_s);
    while (!failures_s_.empty() && now_s - failures_s_.front() > options_.crash_loop_window_s) failures_s_.pop_front();
    if (static_cast<int>(failures_s_.size()) >= options_.crash_loop_restarts) {
      // Rest, then start over: what crashed may have been another process or a device.
      reset();
      delay_s_ = options_.crash_loop_cooldown_s;
      return Decision::kCrashLoop;
    }
  }
  delay_s_ = std::min(options_.max_delay_s, options_.initial_delay_s * std::pow(options_.factor, consecutive_));
  ++consecutive_;
  return Decision::kRestart;
}

void RestartTracker::reset() {
  failures_s_.clear();
  consecutive_ = 0;
  delay_s_ = 0.0;
}

}  // namespace cairn::procman
