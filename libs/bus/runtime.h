#pragma once

// The frame every cairn process runs in: standard flags, options, the bus, a status
// heartbeat once a second, timers on bus time, clean shutdown on SIGINT/SIGTERM (live and
// offline alike: the shutdown hooks run), and offline mode. Offline, the input log is read
// as fast as possible and its events are fed in log order to the same handlers as live;
// everything published is written to the output log. Time is the log's, so the same input
// gives the same output bytes. A source (the simulator) runs offline without input for
// --duration seconds of log time: its timers fire back to back.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bus/bus.h"
#include "bus/command_line.h"
#include "core/options.h"

namespace cairn::bus {

class LogWriter;
class OfflineBus;

class Runtime {
 public:
  Runtime(std::string default_name, ProcessFlags flags);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  Bus& bus() { return *bus_; }
  const std::string& name() const { return name_; }
  bool offline() const { return !flags_.offline_input.empty() || flags_.duration_s > 0; }
  Utime now() const { return bus_->now(); }
  const ProcessFlags& flags() const { return flags_; }

  // Loads --config into T; throws options::Error when it is absent or invalid.
  template <class T> T loadOptions() const {
    if (flags_.config_path.empty()) throw options::Error(name_ + ": --config FILE is required");
    return options::loadFile<T>(flags_.config_path);
  }

  // Calls fn every period_s of bus time (log time when offline).
  void every(double period_s, std::function<void()> fn);
  // Runs at shutdown, before the last heartbeat; may still publish.
  void onShutdown(std::function<void()> fn);
  void setState(std::string state) { state_ = std::move(state); }
  // Ends run() at the next turn of the loop; run() then returns exit_code.
  void requestStop(int exit_code = 0) {
    stop_requested_ = true;
    exit_code_ = exit_code;
  }

  // Runs until stopped (live) or to the end of the input log (offline). Returns the exit code.
  int run();

  std::string statusChannel() const;
  void publishStatus();

 private:
  struct Timer {
    Utime period;
    Utime next_due;
    std::function<void()> fn;
  };
  int runLive();
  int runOffline();
  int runGenerate();
  void fireTimersUpTo(Utime t);
  void startTimers(Utime t0);
  Utime nextTimerDue() const;
  void shutdown();

  std::string name_;
  ProcessFlags flags_;
  std::unique_ptr<LogWriter> output_;
  std::unique_ptr<Bus> bus_;
  OfflineBus* offline_bus_ = nullptr;
  std::vector<Timer> timers_;
  std::vector<std::function<void()>> shutdown_hooks_;
  std::string state_ = "running";
  Utime start_utime_ = 0;
  bool stop_requested_ = false;
  int exit_code_ = 0;
};

// Parses the standard flags that `info`'s modes call for (plus any the process adds),
// builds the runtime, calls setup, and runs. Exit codes: 0 done, 1 runtime failure, 2 bad
// flags or configuration.
int runProcess(int argc, char** argv, const ProcessInfo& info, const std::function<void(Runtime&)>& setup,
               const std::function<void(CLI::App&)>& add_flags = nullptr);

}  // namespace cairn::bus
