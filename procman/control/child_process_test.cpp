#include "control/child_process.h"

#include <signal.h>

#include "control/test_clock.h"
#include "testing/catch.h"

namespace cairn::procman {
namespace {

CommandSpec shell(const std::string& script) {
  CommandSpec spec;
  spec.name = "test";
  spec.argv = {"sh", "-c", script};
  return spec;
}

int waitExit(ChildProcess& child, OutputBuffer* out) {
  std::optional<int> code;
  REQUIRE(testing::tickUntil([&](double) { code = child.poll(out); }, [&] { return code.has_value(); }, 10.0));
  return *code;
}

}  // namespace

TEST_CASE("a child's output, environment, directory and exit code come back") {
  CommandSpec spec = shell("echo out; echo err >&2; echo $CAIRN_TEST_VAR; pwd; exit 3");
  spec.env = {"CAIRN_TEST_VAR=hello"};
  spec.working_directory = "/tmp";
  std::string error;
  auto child = ChildProcess::start(spec, &error);
  REQUIRE(child);
  OutputBuffer out;
  CHECK(waitExit(*child, &out) == 3);
  const std::vector<std::string> lines(out.lines().begin(), out.lines().end());
  CHECK(lines == std::vector<std::string>{"out", "err", "hello", "/tmp"});
}

TEST_CASE("a program that cannot be executed is reported, not run") {
  CommandSpec spec;
  spec.argv = {"/nonexistent/cairn-nothing"};
  std::string error;
  CHECK_FALSE(ChildProcess::start(spec, &error));
  CHECK(error == "cannot start /nonexistent/cairn-nothing: No such file or directory");
}

TEST_CASE("signals reach the whole process group") {
  std::string error;
  auto child = ChildProcess::start(shell("sleep 30 & sleep 30 & wait"), &error);
  REQUIRE(child);
  child->signal(SIGTERM);
  CHECK(waitExit(*child, nullptr) == 128 + SIGTERM);
}

TEST_CASE("cpu and memory of a running child can be sampled") {
  std::string error;
  auto child = ChildProcess::start(shell("while :; do :; done"), &error);
  REQUIRE(child);
  ResourceSampler sampler;
  REQUIRE(sampler.sampleGroup(child->pid(), testing::now()));
  const double t0 = testing::now();
  testing::tickUntil([](double) {}, [&] { return testing::now() - t0 > 0.3; }, 1.0);
  REQUIRE(sampler.sampleGroup(child->pid(), testing::now()));
  CHECK(sampler.cpuPercent() > 20.0);
  CHECK(sampler.rssBytes() > 0);
}

}  // namespace cairn::procman
