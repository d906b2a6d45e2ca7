#pragma once

// Child processes for integration tests: spawn, signal, wait with a deadline.

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cairn::testing {

class ChildProcess {
 public:
  // Starts argv[0] (searched in PATH) with stdout/stderr appended to log_path.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();  // kills the child if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig);
  // Exit code once exited (128 + signal when killed), nullopt if still running.
  std::optional<int> poll();
  std::optional<int> waitFor(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

// Calls step() until done() or the deadline; returns done().
bool waitUntil(const std::function<bool()>& done, const std::function<void()>& step, std::chrono::milliseconds deadline);

// Runs argv to its end, output appended to log_path: its exit code, or -1 (killed) after timeout.
int runToEnd(const std::vector<std::string>& argv, const std::string& log_path, std::chrono::milliseconds timeout);

// A path in the temp folder unique to this test process: cairn_<suite>_<pid>_<name>.
std::string tempPath(const std::string& suite, const std::string& name);

// Where the cairn executables and the source tree are, fixed at build time.
std::string binDir();
std::string sourceDir();

}  // namespace cairn::testing
