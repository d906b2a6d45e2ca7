#include "control/managed_command.h"

#include <fstream>
#include <iterator>

#include <signal.h>
#include <sys/wait.h>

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
  return o;
}

}  // namespace

TEST_CASE("a command starts when wanted and stops with SIGINT") {
  ManagedCommand c(shell("sleep 30"), "");
  c.setRun(true);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kRunning; }));
  CHECK(c.status().pid > 0);
  c.setRun(false);
  REQUIRE(until(c, [&] { return c.status().state == CommandState::kStopped; }));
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

TEST_CASE("on_failure leaves a clean exit alone; always restarts it") {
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
