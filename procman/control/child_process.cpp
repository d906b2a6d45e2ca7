#include "control/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace cairn::procman {
namespace {

// Everything between fork and exec must be async-signal-safe: no allocation here.
[[noreturn]] void execChild(const std::vector<char*>& argv, const std::vector<char*>& env, const char* cwd,
                            int output_fd, int error_fd, pid_t parent) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the deputy died before prctl took effect
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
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
  if (pid == 0) execChild(argv, env, spec.working_directory.c_str(), output[1], exec_error[1], parent);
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

bool ResourceSampler::sample(pid_t pid, double now_s) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  // Fields after the parenthesised name; utime and stime are fields 14 and 15.
  std::istringstream fields(line.substr(line.rfind(')') + 2));
  std::string field;
  std::vector<std::string> values;
  while (fields >> field) values.push_back(field);
  if (values.size() < 22) return false;
  const double ticks = static_cast<double>(sysconf(_SC_CLK_TCK));
  const double cpu_s = (std::stod(values[11]) + std::stod(values[12])) / ticks;
  rss_bytes_ = std::stol(values[21]) * sysconf(_SC_PAGESIZE);
  if (last_cpu_s_ >= 0 && now_s > last_now_s_) cpu_percent_ = 100.0 * (cpu_s - last_cpu_s_) / (now_s - last_now_s_);
  last_cpu_s_ = cpu_s;
  last_now_s_ = now_s;
  return true;
}

}  // namespace cairn::procman
