#pragma once

// One command under management: start when wanted, stop with SIGINT -> SIGTERM ->
// SIGKILL, restart by policy with back-off, rest after a crash loop and try again later,
// never restart what exited with a configuration error (exit code 2).

#include <optional>
#include <string>

#include "control/child_process.h"
#include "control/restart_policy.h"

namespace cairn::procman {

enum class CommandState { kStopped, kRunning, kStopping, kExited, kFailedToStart, kCrashLoop, kWaitingRestart };
std::string toString(CommandState state);

struct CommandStatus {
  std::string name;
  CommandState state = CommandState::kStopped;
  int pid = 0;
  int exit_code = -1;
  int restarts = 0;
  double cpu_percent = 0.0;
  long rss_bytes = 0;
  double uptime_s = 0.0;
  std::string last_error;
};

class ManagedCommand {
 public:
  // Output goes to log_path (appended) when it is not empty.
  ManagedCommand(CommandSpec spec, const std::string& log_path, BackOffOptions back_off = {});

  const CommandSpec& spec() const { return spec_; }
  // A changed spec takes effect at the next start (a running command is restarted).
  void setSpec(const CommandSpec& spec);
  void setRun(bool run);
  bool wantsRun() const { return run_; }
  void requestRestart();

  // Advances the state machine; now_s is a monotonic clock in seconds.
  void tick(double now_s);
  CommandStatus status() const;
  OutputBuffer& output() { return output_; }
  bool isAlive() const { return child_.has_value(); }

 private:
  void start(double now_s);
  void beginStop(double now_s);
  void onExit(int exit_code, double now_s);

  CommandSpec spec_;
  OutputBuffer output_;
  RestartTracker tracker_;
  std::optional<ChildProcess> child_;
  ResourceSampler sampler_;
  CommandState state_ = CommandState::kStopped;
  bool run_ = false;
  bool start_pending_ = false;  // start as soon as nothing runs
  int stop_stage_ = 0;          // 1 SIGINT sent, 2 SIGTERM sent, 3 SIGKILL sent
  double stop_deadline_s_ = 0.0;
  double started_s_ = 0.0;
  double restart_at_s_ = 0.0;
  double last_sample_s_ = -1.0;
  int exit_code_ = -1;
  int restarts_ = 0;
  double now_s_ = 0.0;
  // "; last output: LINE; output in LOG" for the errors of a command that failed.
  std::string outputHint() const;
  std::string last_error_;
  std::string log_path_;  // where its output goes, named in the errors of a failing command
};

}  // namespace cairn::procman
