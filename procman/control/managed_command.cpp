#include "control/managed_command.h"

#include <signal.h>

namespace cairn::procman {

std::string toString(CommandState state) {
  switch (state) {
    case CommandState::kStopped: return "stopped";
    case CommandState::kRunning: return "running";
    case CommandState::kStopping: return "stopping";
    case CommandState::kExited: return "exited";
    case CommandState::kFailedToStart: return "failed_to_start";
    case CommandState::kCrashLoop: return "crash_loop";
    case CommandState::kWaitingRestart: return "waiting_restart";
  }
  return "stopped";
}

ManagedCommand::ManagedCommand(CommandSpec spec, const std::string& log_path, BackOffOptions back_off)
    : spec_(std::move(spec)), tracker_(back_off), log_path_(log_path) {
  if (!log_path.empty() && !output_.openFile(log_path)) last_error_ = "cannot open " + log_path;
}

void ManagedCommand::setSpec(const CommandSpec& spec) {
  const bool changed = spec.argv != spec_.argv || spec.env != spec_.env ||
                       spec.working_directory != spec_.working_directory;
  spec_ = spec;
  if (changed && child_) requestRestart();
}

void ManagedCommand::setRun(bool run) {
  if (run && !run_) {
    start_pending_ = true;
    tracker_.reset();
  }
  if (!run) start_pending_ = false;
  run_ = run;
}

void ManagedCommand::requestRestart() {
  if (!run_) return;
  start_pending_ = true;
  tracker_.reset();
  if (child_) beginStop(now_s_);
}

void ManagedCommand::start(double now_s) {
  start_pending_ = false;
  std::string error;
  child_ = ChildProcess::start(spec_, &error);
  if (!child_) {
    last_error_ = error;
    onExit(127, now_s);  // a failed start counts as a failed run for the restart policy
    if (state_ == CommandState::kExited) state_ = CommandState::kFailedToStart;
    return;
  }
  state_ = CommandState::kRunning;
  started_s_ = now_s;
  stop_stage_ = 0;
  last_sample_s_ = -1.0;
  sampler_ = ResourceSampler();
}

void ManagedCommand::beginStop(double now_s) {
  if (!child_ || stop_stage_ > 0) return;
  child_->signal(SIGINT);
  stop_stage_ = 1;
  stop_deadline_s_ = now_s + spec_.stop_timeout_s;
  state_ = CommandState::kStopping;
}

void ManagedCommand::onExit(int exit_code, double now_s) {
  exit_code_ = exit_code;
  const bool stopped_by_us = stop_stage_ > 0;
  child_.reset();
  stop_stage_ = 0;
  if (stopped_by_us || !run_) {
    state_ = CommandState::kStopped;
    return;
  }
  switch (tracker_.onExit(spec_.restart, exit_code, now_s - started_s_, now_s)) {
    case RestartTracker::Decision::kStayDown:
      state_ = CommandState::kExited;
      break;
    case RestartTracker::Decision::kRestart:
      state_ = CommandState::kWaitingRestart;
      restart_at_s_ = now_s + tracker_.delay();
      break;
    case RestartTracker::Decision::kCrashLoop:
      state_ = CommandState::kCrashLoop;
      restart_at_s_ = now_s + tracker_.delay();
      last_error_ = "crash loop: " + std::to_string(restarts_) + " restarts, last exit code " + std::to_string(exit_code) +
                    "; trying again in " + std::to_string(static_cast<int>(tracker_.delay())) + " s" + outputHint();
      break;
    case RestartTracker::Decision::kConfigurationError:
      state_ = CommandState::kExited;
      last_error_ = "configuration error (exit code 2): not restarted; fix its config or flags, then start it" + outputHint();
      break;
  }
}

std::string ManagedCommand::outputHint() const {
  std::string hint;
  if (!output_.lines().empty()) {
    std::string last = output_.lines().back();
    if (last.size() > 200) last = last.substr(0, 200) + "...";
    hint += "; last output: " + last;
  }
  if (!log_path_.empty()) hint += "; output in " + log_path_;
  return hint;
}

void ManagedCommand::tick(double now_s) {
  now_s_ = now_s;
  if (child_) {
    if (auto code = child_->poll(&output_)) onExit(*code, now_s);
  }
  if (child_ && stop_stage_ > 0 && now_s >= stop_deadline_s_) {
    // Escalate: SIGTERM, then SIGKILL, each after another stop timeout.
    child_->signal(stop_stage_ == 1 ? SIGTERM : SIGKILL);
    ++stop_stage_;
    stop_deadline_s_ = now_s + spec_.stop_timeout_s;
  }
  if (child_ && !run_) beginStop(now_s);
  if (!child_ && run_) {
    if (start_pending_) {
      start(now_s);
    } else if ((state_ == CommandState::kWaitingRestart || state_ == CommandState::kCrashLoop) && now_s >= restart_at_s_) {
      ++restarts_;
      start(now_s);
    }
  }
  if (child_ && now_s - last_sample_s_ >= 1.0) {
    sampler_.sampleGroup(child_->pid(), now_s);
    last_sample_s_ = now_s;
  }
}

CommandStatus ManagedCommand::status() const {
  CommandStatus s;
  s.name = spec_.name;
  s.state = state_;
  s.pid = child_ ? child_->pid() : 0;
  s.exit_code = exit_code_;
  s.restarts = restarts_;
  s.cpu_percent = child_ ? sampler_.cpuPercent() : 0.0;
  s.rss_bytes = child_ ? sampler_.rssBytes() : 0;
  s.uptime_s = child_ ? now_s_ - started_s_ : 0.0;
  s.last_error = last_error_;
  return s;
}

}  // namespace cairn::procman
