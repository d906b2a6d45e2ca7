#pragma once

#include <deque>

#include "control/command_spec.h"

namespace cairn::procman {

struct BackOffOptions {
  double initial_delay_s = 0.5;
  double max_delay_s = 30.0;
  double factor = 2.0;
  int crash_loop_restarts = 5;      // this many failures within the window ...
  double crash_loop_window_s = 30.0;  // ... is a crash loop: stop restarting for a while
  double crash_loop_cooldown_s = 120.0;  // then try again, from a fresh back-off
  double healthy_after_s = 10.0;    // a run this long resets the back-off
};

// A process's exit code for "bad flags or configuration" (bus/runtime.h): running it again
// changes nothing until someone fixes the file, so it is never restarted.
constexpr int kConfigurationErrorExitCode = 2;

// Decides whether and when a command that ended is started again.
class RestartTracker {
 public:
  explicit RestartTracker(BackOffOptions options = {}) : options_(options) {}

  enum class Decision { kStayDown, kRestart, kCrashLoop, kConfigurationError };
  // Called when a run that lasted run_s ended at now_s with exit_code.
  Decision onExit(RestartPolicy policy, int exit_code, double run_s, double now_s);
  // The delay before the restart that onExit asked for (after a crash loop: its cool-down).
  double delay() const { return delay_s_; }
  void reset();

 private:
  BackOffOptions options_;
  std::deque<double> failures_s_;
  double delay_s_ = 0.0;
  int consecutive_ = 0;
};

}  // namespace cairn::procman
