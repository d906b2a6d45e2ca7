#include "bus/runtime.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "bus/log_file.h"
#include "cairn/process_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "testing/catch.h"
#include "testing/read_file.h"

namespace cairn::bus {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_runtime_test_" + name)).string();
}

// 5 s of CMD_VEL at 10 Hz, plus one undecodable message.
std::string writeInput() {
  const std::string path = tempPath("input.lcmlog");
  LogWriter writer(path);
  for (int i = 0; i < 50; ++i) {
    cairn::twist_command_t cmd{};
    cmd.utime = 1'000'000'000 + i * 100'000;
    cmd.vx_mps = 0.1 * i;
    std::vector<uint8_t> bytes(static_cast<size_t>(cmd.getEncodedSize()));
    cmd.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    writer.write(cmd.utime, "CMD_VEL", bytes.data(), bytes.size());
    if (i == 10) writer.write(cmd.utime, "CMD_VEL", "junk", 4);
  }
  return path;
}

// A process that doubles every command and counts them in a 2 Hz timer.
void runDoubler(const std::string& input, const std::string& output, int* timer_calls, ProcessFlags flags = {}) {
  flags.offline_input = input;
  flags.offline_output = output;
  Runtime runtime("doubler", flags);
  runtime.bus().subscribe<cairn::twist_command_t>("CMD_VEL", [&runtime](const cairn::twist_command_t& cmd) {
    cairn::twist_command_t doubled = cmd;
    doubled.vx_mps *= 2.0;
    runtime.bus().publish("CMD_VEL_DOUBLED", doubled);
  });
  runtime.every(0.5, [timer_calls] { ++*timer_calls; });
  REQUIRE(runtime.run() == 0);
}

}  // namespace

TEST_CASE("offline mode feeds the handlers in log order and is deterministic") {
  const std::string input = writeInput();
  int calls_a = 0, calls_b = 0;
  runDoubler(input, tempPath("out_a.lcmlog"), &calls_a);
  runDoubler(input, tempPath("out_b.lcmlog"), &calls_b);
  CHECK(cairn::testing::readFileBytes(tempPath("out_a.lcmlog")) == cairn::testing::readFileBytes(tempPath("out_b.lcmlog")));
  // Log time spans 4.9 s: timers at 0.5 s steps fire 9 times.
  CHECK(calls_a == 9);
  CHECK(calls_b == 9);

  LogReader reader(tempPath("out_a.lcmlog"));
  int doubled = 0;
  cairn::process_status_t last_status;
  Utime last_utime = 0;
  while (auto event = reader.next()) {
    CHECK(event->utime >= last_utime);
    last_utime = event->utime;
    if (event->channel == "CMD_VEL_DOUBLED") {
      cairn::twist_command_t cmd;
      REQUIRE(cmd.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0);
      CHECK(cmd.vx_mps == Approx(0.2 * doubled));
      CHECK(event->utime == cmd.utime);
      ++doubled;
    } else if (event->channel == "STATUS_DOUBLER") {
      REQUIRE(last_status.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0);
    }
  }
  CHECK(doubled == 50);
  CHECK(last_status.state == "stopped");
  CHECK(last_status.offline);
  CHECK(last_status.pid == 0);
  bool saw_cmd_vel = false;
  for (const auto& channel : last_status.channels) {
    if (channel.channel != "CMD_VEL") continue;
    saw_cmd_vel = true;
    CHECK(channel.received == 51);
    CHECK(channel.decode_errors == 1);
  }
  CHECK(saw_cmd_vel);
}

// What `fn` writes to stderr (file descriptor 2, where the runtime prints progress).
template <class Fn> std::string stderrOf(Fn fn) {
  const std::string path = tempPath("stderr.txt");
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  std::FILE* file = std::fopen(path.c_str(), "w");
  REQUIRE(file != nullptr);
  ::dup2(::fileno(file), STDERR_FILENO);
  fn();
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  std::fclose(file);
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int countOf(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST_CASE("offline, the progress line goes to a stderr that is not a terminal only with --progress") {
  const std::string input = writeInput();
  int calls = 0;
  // Captured stderr is a file, not a terminal: the summary alone.
  const std::string quiet = stderrOf([&] { runDoubler(input, tempPath("out_quiet.lcmlog"), &calls); });
  CHECK(countOf(quiet, "doubler: offline done: 51 messages, 4.9 s of log") == 1);
  CHECK(countOf(quiet, "of log (") == 0);

  ProcessFlags flags;
  flags.progress = true;
  flags.progress_interval_s = 0.0;  // a line at every event, so the test needs no clock
  const std::string loud = stderrOf([&] { runDoubler(input, tempPath("out_loud.lcmlog"), &calls, flags); });
  CHECK(countOf(loud, "doubler: offline done") == 1);
  CHECK(countOf(loud, " / 4.9 s of log (") == 51);  // log time done of the total
  CHECK(countOf(loud, "x real time, ETA ") == 51);
  CHECK(countOf(loud, "doubler: 4.9 / 4.9 s of log (100 %)") >= 1);
  // The progress line changes nothing in the output log.
  CHECK(cairn::testing::readFileBytes(tempPath("out_quiet.lcmlog")) == cairn::testing::readFileBytes(tempPath("out_loud.lcmlog")));
  CHECK(ProcessFlags{}.progress_interval_s == 1.0);  // by default about once a second of wall time
}

TEST_CASE("offline mode without an output log is a configuration error") {
  ProcessFlags flags;
  flags.offline_input = writeInput();
  CHECK_THROWS_AS(Runtime("x", flags), options::Error);
}

TEST_CASE("a source runs offline for a duration of log time") {
  const auto generate = [](const std::string& out) {
    ProcessFlags flags;
    flags.duration_s = 2.0;
    flags.start_utime = 5'000'000;
    flags.offline_output = out;
    Runtime runtime("source", flags);
    int count = 0;
    runtime.every(0.1, [&] {
      cairn::twist_command_t cmd{};
      cmd.utime = runtime.now();
      cmd.vx_mps = count++;
      runtime.bus().publish("CMD_VEL", cmd);
    });
    REQUIRE(runtime.run() == 0);
    return count;
  };
  CHECK(generate(tempPath("gen_a.lcmlog")) == 20);
  CHECK(generate(tempPath("gen_b.lcmlog")) == 20);
  CHECK(cairn::testing::readFileBytes(tempPath("gen_a.lcmlog")) == cairn::testing::readFileBytes(tempPath("gen_b.lcmlog")));
  LogReader reader(tempPath("gen_a.lcmlog"));
  auto first = reader.next();
  REQUIRE(first);
  CHECK(first->utime == 5'100'000);
}

TEST_CASE("status channels are named after the process") {
  ProcessFlags flags;
  flags.offline_input = writeInput();
  flags.offline_output = tempPath("status.lcmlog");
  Runtime runtime("feature-extractor", flags);
  CHECK(runtime.statusChannel() == "STATUS_FEATURE_EXTRACTOR");
}

}  // namespace cairn::bus
