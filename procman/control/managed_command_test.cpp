#include "control/managed_command.h"

#include <fstream>
#include <iterator>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "control/test_clock.h"
#include "testing/catch.h"

namespace cairn::procman {
namespace {

CommandSpec shell(const std::string& script, RestartPolicy restart = RestartPolicy::kNever, double stop_timeout_s = 3.0) {
  CommandSpec spec;
  spec.name = "test";
  spec.argv = {"sh", "-c", script};
  spec.restart = restart;
  spec.stop_timeout_s = stop_timeout_s;
  return spec;
}

bool until(ManagedCommand& c, const std::function<bool()>& done, double timeout_s = 10.0) {
  return testing::tickUntil([&](double now) { c.tick(now); }, done, timeout_s);
}

BackOffOptions fastBackOff() {
  BackOffOptions o;
  o.initial_delay_s = 0.05;
  o.max_delay_s = 0.2;
  o.crash_loop_restarts = 4;
  o.crash_loop_window_s = 10.0;
  o.crash_loop_cooldown_s = 0.5;
  return o;
}

}  // namespace

TEST_CASE("a command starts when wanted and stops with SIGINT") {
  // A stop timeout far beyond any stall of a loaded machine: with 3 s, a tick late by more
  // than that escalated to SIGTERM (exit code 143) once in a full ctest beside other builds.
  ManagedCommand c(shell("sleep 30", RestartPolicy::kNever, 60.0), "");
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kRunning; }));
  CHECK(c.status().pid > 0);
  c.setRun(false);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kStopped; }, 30.0));
  CHECK(c.status().exit_code == 128 + SIGINT);
  CHECK_FALSE(c.isAlive());
}

TEST_CASE("a command that ignores SIGINT and SIGTERM is killed") {
  // The shell ignores both; escalation ends with SIGKILL after two short timeouts.
  ManagedCommand c(shell("trap '' INT TERM; while :; do sleep 0.05; done", RestartPolicy::kNever, 0.2), "");
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kRunning; }));
  // Give the shell time to install its traps before stopping it.
  const double t0 = testing::now();
  until(c, [&] { return testing::now() - t0 > 0.2; });
  const double stop_start = testing::now();
  c.setRun(false);
  REQUIRE(until(c, [&] { return !c.isAlive(); }));
  CHECK(c.status().exit_code == 128 + SIGKILL);
  CHECK(testing::now() - stop_start >= 0.4);
}

TEST_CASE("on_failure restarts a failing command with back-off, then detects a crash loop") {
  ManagedCommand c(shell("exit 1", RestartPolicy::kOnFailure), "", fastBackOff());
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kCrashLoop; }));
  CHECK(c.status().restarts == 3);
  CHECK(c.status().last_error.find("crash loop") == 0);
}

TEST_CASE("after a crash loop's cool-down the command is tried again") {
  // It fails until a file appears, as a process does whose device comes back.
  const std::string flag = "/tmp/cairn_crash_loop_" + std::to_string(getpid());
  std::remove(flag.c_str());
  ManagedCommand c(shell("test -e " + flag + " || exit 1; sleep 30", RestartPolicy::kOnFailure), "", fastBackOff());
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kCrashLoop; }));
  std::ofstream(flag) << "back\n";
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kRunning; }));
  CHECK(c.status().restarts == 4);
  std::remove(flag.c_str());
}

TEST_CASE("a command that exits with a configuration error is not restarted") {
  const std::string log = "/tmp/cairn_managed_command_config_" + std::to_string(getpid()) + ".log";
  ManagedCommand c(shell("echo 'mapper.yaml:3:1: unknown key resolutoin'; exit 2", RestartPolicy::kAlways), log, fastBackOff());
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kExited; }));
  const double t0 = testing::now();
  until(c, [&] { return testing::now() - t0 > 0.5; });  // several back-off delays
  CHECK(c.status().state == CommandState::kExited);
  CHECK(c.status().restarts == 0);
  CHECK(c.status().exit_code == 2);
  CHECK(c.status().last_error.find("configuration error") == 0);
  // Why, and where the rest of its output is.
  CHECK(c.status().last_error.find("last output: mapper.yaml:3:1: unknown key resolutoin") != std::string::npos);
  CHECK(c.status().last_error.find("output in " + log) != std::string::npos);
  std::remove(log.c_str());
}

TEST_CASE("the grandchildren of a wrapper script die with the deputy, even when it is killed") {
  // A deputy stand-in that runs a wrapper script whose child outlives it, then is SIGKILLed.
  const std::string pid_file = "/tmp/cairn_grandchild_" + std::to_string(getpid());
  std::remove(pid_file.c_str());
  const pid_t deputy = fork();
  REQUIRE(deputy >= 0);
  if (deputy == 0) {
    ManagedCommand c(shell("sleep 300 & echo $! > " + pid_file + "; wait"), "");
    c.setRun(true);
    for (;;) {
      c.tick(testing::now());
      usleep(10000);
    }
  }
  pid_t grandchild = 0;
  REQUIRE(testing::tickUntil([&](double) { std::ifstream(pid_file) >> grandchild; }, [&] { return grandchild > 0; }, 10.0));
  REQUIRE(::kill(grandchild, 0) == 0);
  ::kill(deputy, SIGKILL);
  waitpid(deputy, nullptr, 0);
  // The grandchild is not ours to reap: it is gone once kill(pid, 0) fails (or it is a zombie of init's).
  const auto gone = [&] {
    if (::kill(grandchild, 0) != 0) return true;
    std::ifstream stat("/proc/" + std::to_string(grandchild) + "/stat");
    std::string all;
    std::getline(stat, all);
    return all.find(") Z ") != std::string::npos;
  };
  CHECK(testing::tickUntil([](double) {}, gone, 10.0));
  std::remove(pid_file.c_str());
}

TEST_CASE("CPU and memory are those of the whole process group, wrapper scripts included") {
  // The shell is tiny; the memory is in its child, which holds 64 MB.
  ManagedCommand c(shell("python3 -c 'import time; b = bytearray(64 << 20); time.sleep(30)' & wait"), "");
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().rss_bytes > 60L << 20; }, 20.0));
}

TEST_CASE("on_failure leaves a clean exit alone, and always restarts it") {
  ManagedCommand clean(shell("exit 0", RestartPolicy::kOnFailure), "", fastBackOff());
  clean.setRun(true);
  REQUIRE(until(clean, [&] { return clean.status().state == CommandState::kExited; }));
  CHECK(clean.status().exit_code == 0);
  ManagedCommand always(shell("exit 0", RestartPolicy::kAlways), "", fastBackOff());
  always.setRun(true);
  REQUIRE(until(always, [&] { return always.status().restarts >= 2; }));
}

TEST_CASE("a command whose program is missing is failed_to_start, not running") {
  CommandSpec spec;
  spec.name = "missing";
  spec.argv = {"/nonexistent/program"};
  ManagedCommand c(spec, "");
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kFailedToStart; }));
  CHECK(c.status().last_error.find("No such file") != std::string::npos);
}

TEST_CASE("a restart request gives a new process") {
  ManagedCommand c(shell("sleep 30"), "");
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kRunning; }));
  const int first = c.status().pid;
  c.requestRestart();
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kRunning && c.status().pid != first; }));
  // The first one is gone and reaped: no zombie left behind.
  CHECK(waitpid(first, nullptr, WNOHANG) == -1);
}

TEST_CASE("output goes to the log file and the ring buffer") {
  const std::string log = "/tmp/cairn_managed_command_test.log";
  std::remove(log.c_str());
  ManagedCommand c(shell("for i in 1 2 3; do echo line $i; done"), log);
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kExited; }));
  CHECK(c.output().lines().size() == 3);
  CHECK(c.output().takeNewLines().back() == "line 3");
  std::ifstream in(log);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(all == "line 1\nline 2\nline 3\n");
}

}  // namespace cairn::procman
