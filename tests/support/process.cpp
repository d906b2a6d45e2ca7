#include "support/process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace cairn::testing {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& log_path) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const int rc = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
}

ChildProcess::~ChildProcess() {
  if (!poll()) {
    ::kill(pid_, SIGKILL);
    waitFor(std::chrono::milliseconds(5000));
  }
}

void ChildProcess::signal(int sig) {
  if (!exit_code_) ::kill(pid_, sig);
}

std::optional<int> ChildProcess::poll() {
  if (exit_code_) return exit_code_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return exit_code_;
}

std::optional<int> ChildProcess::waitFor(std::chrono::milliseconds timeout) {
  waitUntil([this] { return poll().has_value(); }, [] { std::this_thread::sleep_for(std::chrono::milliseconds(5)); },
            timeout);
  return exit_code_;
}

bool waitUntil(const std::function<bool()>& done, const std::function<void()>& step, std::chrono::milliseconds deadline) {
  const auto end = std::chrono::steady_clock::now() + deadline;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    step();
  }
  return true;
}

std::string binDir() { return CAIRN_BIN_DIR; }

std::string sourceDir() { return CAIRN_SOURCE_DIR; }

int runToEnd(const std::vector<std::string>& argv, const std::string& log_path, std::chrono::milliseconds timeout) {
  ChildProcess child(argv, log_path);
  return child.waitFor(timeout).value_or(-1);
}

std::string tempPath(const std::string& suite, const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_" + suite + "_" + std::to_string(getpid()) + "_" + name))
      .string();
}

}  // namespace cairn::testing
