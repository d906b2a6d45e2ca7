#include "control/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace cairn::procman {
namespace {

// What the keeper gets when the deputy dies, however it dies (PR_SET_PDEATHSIG).
const int kDeputyGone = SIGRTMIN + 3;
volatile sig_atomic_t g_deputy_gone = 0;
void onDeputyGone(int) { g_deputy_gone = 1; }

// Everything between fork and exec must be async-signal-safe: no allocation here.
[[noreturn]] void execCommand(const std::vector<char*>& argv, const std::vector<char*>& env, const char* cwd,
                              int output_fd, int error_fd) {
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  ::signal(kDeputyGone, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  dup2(output_fd, 1);
  dup2(output_fd, 2);
  const int devnull = open("/dev/null", O_RDONLY);
  if (devnull >= 0) dup2(devnull, 0);
  if (cwd && *cwd && chdir(cwd) != 0) {
    const int e = errno;
    (void)!write(error_fd, &e, sizeof e);
    _exit(127);
  }
  for (char* entry : env) {
    if (entry) putenv(entry);
  }
  execvp(argv[0], argv.data());
  const int e = errno;
  (void)!write(error_fd, &e, sizeof e);
  _exit(127);
}

// The group's keeper: the process the deputy starts, leader of the command's process
// group. It runs the command as its child and mirrors its exit; if the deputy dies, even
// by SIGKILL, the keeper takes the whole group with it, grandchildren of wrapper scripts
// included (PR_SET_PDEATHSIG reaches only a direct child). Signals the deputy sends to the
// group reach the command directly; the keeper ignores them.
[[noreturn]] void keepGroup(const std::vector<char*>& argv, const std::vector<char*>& env, const char* cwd,
                            int output_fd, int error_fd, pid_t deputy) {
  setpgid(0, 0);
  sigset_t block;
  sigemptyset(&block);
  sigaddset(&block, kDeputyGone);
  sigaddset(&block, SIGCHLD);
  sigprocmask(SIG_BLOCK, &block, nullptr);
  ::signal(kDeputyGone, onDeputyGone);
  ::signal(SIGCHLD, [](int) {});
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_IGN);
  prctl(PR_SET_PDEATHSIG, kDeputyGone);
  if (getppid() != deputy) _exit(127);  // the deputy died before prctl took effect
  const pid_t keeper = getpid();
  const pid_t command = fork();
  if (command < 0) {
    const int e = errno;
    (void)!write(error_fd, &e, sizeof e);
    _exit(127);
  }
  if (command == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != keeper) _exit(127);
    execCommand(argv, env, cwd, output_fd, error_fd);
  }
  close(error_fd);
  close(output_fd);
  sigset_t wait_mask;
  sigprocmask(SIG_SETMASK, nullptr, &wait_mask);
  sigdelset(&wait_mask, kDeputyGone);
  sigdelset(&wait_mask, SIGCHLD);
  for (;;) {
    int status = 0;
    const pid_t done = waitpid(command, &status, WNOHANG);
    if (done == command) _exit(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
    if (g_deputy_gone) {
      ::kill(-keeper, SIGKILL);  // the keeper too, last
      _exit(128 + SIGKILL);
    }
    sigsuspend(&wait_mask);
  }
}

}  // namespace

std::optional<ChildProcess> ChildProcess::start(const CommandSpec& spec, std::string* error) {
  if (spec.argv.empty()) {
    *error = "empty command line";
    return std::nullopt;
  }
  int output[2], exec_error[2];
  if (pipe2(output, O_CLOEXEC) != 0 || pipe2(exec_error, O_CLOEXEC) != 0) {
    *error = std::string("pipe: ") + std::strerror(errno);
    return std::nullopt;
  }
  std::vector<std::string> argv_storage = spec.argv, env_storage = spec.env;
  std::vector<char*> argv, env;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto& e : env_storage) env.push_back(e.data());
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    *error = std::string("fork: ") + std::strerror(errno);
    return std::nullopt;
  }
  if (pid == 0) keepGroup(argv, env, spec.working_directory.c_str(), output[1], exec_error[1], parent);
  setpgid(pid, pid);  // also here, so that signals work before the child gets to it
  close(output[1]);
  close(exec_error[1]);
  int child_errno = 0;
  const ssize_t n = read(exec_error[0], &child_errno, sizeof child_errno);
  close(exec_error[0]);
  if (n == sizeof child_errno) {
    waitpid(pid, nullptr, 0);
    close(output[0]);
    *error = "cannot start " + spec.argv[0] + ": " + std::strerror(child_errno);
    return std::nullopt;
  }
  fcntl(output[0], F_SETFL, O_NONBLOCK);
  return ChildProcess(pid, output[0]);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), output_fd_(other.output_fd_), exit_code_(other.exit_code_) {
  other.pid_ = -1;
  other.output_fd_ = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    this->~ChildProcess();
    new (this) ChildProcess(std::move(other));
  }
  return *this;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !exit_code_) {
    ::kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  if (output_fd_ >= 0) close(output_fd_);
}

void ChildProcess::signal(int sig) const {
  if (pid_ > 0 && !exit_code_) ::kill(-pid_, sig);
}

void ChildProcess::drain(OutputBuffer* out) {
  char buffer[4096];
  while (output_fd_ >= 0) {
    const ssize_t n = read(output_fd_, buffer, sizeof buffer);
    if (n > 0) {
      if (out) out->append(buffer, static_cast<size_t>(n));
    } else {
      break;
    }
  }
}

std::optional<int> ChildProcess::poll(OutputBuffer* out) {
  drain(out);
  if (exit_code_ || pid_ <= 0) return exit_code_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    // Whatever the group still runs goes with it.
    ::kill(-pid_, SIGKILL);
    drain(out);
    if (out) out->flushPartialLine();
  }
  return exit_code_;
}

namespace {

// CPU seconds and resident bytes of one process, from /proc/<pid>/stat; false when gone.
bool readStat(const std::string& path, pid_t* group, double* cpu_s, long* rss_bytes) {
  std::ifstream stat(path);
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close_paren = line.rfind(')');
  if (close_paren == std::string::npos || close_paren + 2 > line.size()) return false;
  // Fields after the parenthesised name: state (3), ppid, pgrp (5), ... utime (14), stime (15), ... rss (24).
  std::istringstream fields(line.substr(close_paren + 2));
  std::vector<std::string> values;
  std::string field;
  while (fields >> field) values.push_back(field);
  if (values.size() < 22) return false;
  static const double ticks = static_cast<double>(sysconf(_SC_CLK_TCK));
  static const long page = sysconf(_SC_PAGESIZE);
  *group = static_cast<pid_t>(std::stol(values[2]));
  *cpu_s = (std::stod(values[11]) + std::stod(values[12])) / ticks;
  *rss_bytes = std::stol(values[21]) * page;
  return true;
}

}  // namespace

bool ResourceSampler::sampleGroup(pid_t group, double now_s) {
  double cpu_s = 0.0;
  long rss = 0;
  bool any = false;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    // The leader is the keeper: a fork of the deputy that only waits, whose RSS is the
    // deputy's shared pages.
    if (name == std::to_string(group)) continue;
    pid_t pgrp = 0;
    double process_cpu_s = 0.0;
    long process_rss = 0;
    if (!readStat(entry.path().string() + "/stat", &pgrp, &process_cpu_s, &process_rss) || pgrp != group) continue;
    any = true;
    cpu_s += process_cpu_s;
    rss += process_rss;
  }
  if (!any) return false;
  rss_bytes_ = rss;
  // Processes that ended since the last sample take their CPU time with them: never negative.
  if (last_cpu_s_ >= 0 && now_s > last_now_s_) cpu_percent_ = std::max(0.0, 100.0 * (cpu_s - last_cpu_s_) / (now_s - last_now_s_));
  last_cpu_s_ = cpu_s;
  last_now_s_ = now_s;
  return true;
}

}  // namespace cairn::procman
