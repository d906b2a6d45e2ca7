#include "bus/log_recorder.h"

#include <unistd.h>

#include <filesystem>

#include "bus/log_file.h"
#include "testing/catch.h"

namespace cairn::bus {
namespace {

std::filesystem::path tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cairn_recorder_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<LogEvent> readAll(const std::string& path) {
  std::vector<LogEvent> events;
  LogReader reader(path);
  while (auto e = reader.next()) events.push_back(std::move(*e));
  return events;
}

std::vector<uint8_t> payload(int i, size_t size = 100) { return std::vector<uint8_t>(size, static_cast<uint8_t>(i)); }

}  // namespace

TEST_CASE("log recorder: every event in order, with its stamp, in a file lcm-logplayer reads") {
  const auto dir = tempDir("order");
  LogRecorderOptions options;
  options.path = (dir / "run.lcmlog").string();
  {
    LogRecorder recorder(options);
    for (int i = 0; i < 1000; ++i) {
      const auto data = payload(i);
      REQUIRE(recorder.record(1'000'000 + i, i % 2 ? "ODD" : "EVEN", data.data(), data.size()));
    }
    recorder.drain();
    const auto counts = recorder.counts();
    CHECK(counts.recorded == 1000);
    CHECK(counts.written == 1000);
    CHECK(counts.unwritten_bytes == 0);
    CHECK(counts.files == 1);
  }
  const auto events = readAll(options.path);
  REQUIRE(events.size() == 1000);
  for (int i = 0; i < 1000; ++i) {
    CHECK(events[i].event_number == i);
    CHECK(events[i].utime == 1'000'000 + i);
    CHECK(events[i].channel == (i % 2 ? "ODD" : "EVEN"));
    CHECK(events[i].data == payload(i));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("log recorder: an existing file is refused, or overwritten when forced, or numbered") {
  const auto dir = tempDir("names");
  const std::string path = (dir / "run.lcmlog").string();
  LogRecorderOptions options;
  options.path = path;
  { LogRecorder first(options); }
  CHECK_THROWS_WITH(LogRecorder(options), Catch::Contains("refusing to overwrite"));
  options.force = true;
  CHECK_NOTHROW(LogRecorder(options));
  options.force = false;
  options.increment = true;
  { LogRecorder a(options); CHECK(a.counts().file == path + ".00"); }
  { LogRecorder b(options); CHECK(b.counts().file == path + ".01"); }
  std::filesystem::remove(path + ".00");
  { LogRecorder c(options); CHECK(c.counts().file == path + ".00"); }
  std::filesystem::remove_all(dir);
}

TEST_CASE("log recorder: a strftime pattern names the file, directories are made") {
  const auto dir = tempDir("strftime");
  LogRecorderOptions options;
  options.path = (dir / "sub" / "run-%Y.lcmlog").string();
  options.use_strftime = true;
  LogRecorder recorder(options);
  const std::string file = recorder.counts().file;
  CHECK(file.find("%Y") == std::string::npos);
  CHECK(file.find("run-20") != std::string::npos);
  CHECK(std::filesystem::exists(file));
  std::filesystem::remove_all(dir);
}

TEST_CASE("log recorder: split into numbered files past split_mb, nothing lost between them") {
  const auto dir = tempDir("split");
  LogRecorderOptions options;
  options.path = (dir / "run.lcmlog").string();
  options.increment = true;
  options.split_mb = 0.1;  // ~104 kB: 10 kB events, 10 per file
  int64_t files = 0;
  {
    LogRecorder recorder(options);
    for (int i = 0; i < 35; ++i) {
      const auto data = payload(i, 10'000);
      REQUIRE(recorder.record(i, "SCAN", data.data(), data.size()));
    }
    recorder.drain();
    files = recorder.counts().files;
  }
  CHECK(files == 4);
  int next = 0;
  for (int f = 0; f < files; ++f) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, ".%02d", f);
    const auto events = readAll(options.path + suffix);
    CHECK(std::filesystem::file_size(options.path + suffix) <= 104'858u);
    for (const auto& e : events) CHECK(e.utime == next++);
  }
  CHECK(next == 35);
  std::filesystem::remove_all(dir);
}

TEST_CASE("log recorder: past max_unwritten_mb an event is dropped and counted, later ones are kept") {
  const auto dir = tempDir("backlog");
  // One event larger than the whole backlog bound is dropped; a small one after it passes.
  LogRecorderOptions options;
  options.path = (dir / "run.lcmlog").string();
  options.max_unwritten_mb = 0.01;  // 10 kB
  LogRecorder recorder(options);
  const auto big = payload(1, 20'000);
  const auto small = payload(2, 100);
  CHECK_FALSE(recorder.record(1, "BIG", big.data(), big.size()));
  CHECK(recorder.record(2, "SMALL", small.data(), small.size()));
  recorder.drain();
  const auto counts = recorder.counts();
  CHECK(counts.dropped_backlog == 1);
  CHECK(counts.written == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("log recorder: a full disk is one error, counted, and no crash") {
  if (!std::filesystem::exists("/dev/full")) return;  // not Linux
  LogRecorderOptions options;
  options.path = "/dev/full";
  options.force = true;
  LogRecorder recorder(options);
  const auto data = payload(3, 100'000);
  for (int i = 0; i < 5; ++i) recorder.record(i, "A", data.data(), data.size());
  recorder.drain();
  const auto counts = recorder.counts();
  CHECK_FALSE(counts.write_error.empty());
  CHECK(counts.written + counts.dropped_write == 5);
  CHECK_FALSE(recorder.record(9, "A", data.data(), data.size()));
}

TEST_CASE("log recorder: bad options are refused by name") {
  LogRecorderOptions options;
  CHECK_THROWS_WITH(validate(options), Catch::Contains("no path"));
  options.path = "x.lcmlog";
  options.split_mb = 10;
  CHECK_THROWS_WITH(validate(options), Catch::Contains("needs increment"));
  options.split_mb = 0;
  options.max_unwritten_mb = 0;
  CHECK_THROWS_WITH(validate(options), Catch::Contains("max_unwritten_mb"));
}

}  // namespace cairn::bus
