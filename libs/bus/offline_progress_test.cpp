#include "bus/offline_progress.h"

#include <filesystem>

#include "bus/log_file.h"
#include "testing/catch.h"

namespace cairn::bus {

TEST_CASE("the progress line gives log time done of the total, times real time and the time left") {
  const Utime start = 1'000'000'000;
  OfflineProgress progress("mapper", start, start + secondsToUtime(48.0));
  // 12 s of log in 2 s of wall time: 6x real time, 36 s of log left take 6 s.
  CHECK(progress.line(start + secondsToUtime(12.0), 2.0) ==
        "mapper: 12.0 / 48.0 s of log (25 %), 6.0x real time, ETA 6 s");
  CHECK(progress.line(start + secondsToUtime(2.0), 2.0).find("ETA 46 s") != std::string::npos);
  // Slower than real time, and a long way to go.
  CHECK(progress.line(start + secondsToUtime(1.0), 4.0) ==
        "mapper: 1.0 / 48.0 s of log (2 %), 0.2x real time, ETA 3 min 08 s");
  // Before any wall time passed there is no rate to go by.
  CHECK(progress.line(start, 0.0).find("ETA unknown") != std::string::npos);
}

TEST_CASE("without a known end the progress line gives the log time done and the rate") {
  const Utime start = 5'000'000;
  OfflineProgress progress("fusion", start, std::nullopt);
  CHECK(progress.line(start + secondsToUtime(30.0), 3.0) == "fusion: 30.0 s of log, 10.0x real time");
  // An end before the start (a log whose stamps go back) is no total either.
  OfflineProgress backwards("fusion", start, start - 1);
  CHECK(backwards.line(start + secondsToUtime(30.0), 3.0) == "fusion: 30.0 s of log, 10.0x real time");
}

TEST_CASE("a progress line comes once per interval of wall time") {
  OfflineProgress progress("sim", 0, secondsToUtime(100.0), 3.0);
  CHECK_FALSE(progress.update(secondsToUtime(1.0), 1.0));
  CHECK_FALSE(progress.update(secondsToUtime(2.0), 2.9));
  CHECK(progress.update(secondsToUtime(3.0), 3.0));
  CHECK_FALSE(progress.update(secondsToUtime(4.0), 5.9));
  CHECK(progress.update(secondsToUtime(7.0), 6.5));
}

TEST_CASE("the ETA goes by the rate of the last 30 s of wall time once the run has lasted that long") {
  OfflineProgress progress("mapper", 0, secondsToUtime(1000.0), 1.0);
  // 10x real time for 60 s (600 s of log), then 2x real time for 30 s (60 s more).
  std::optional<std::string> last;
  for (int t = 1; t <= 90; ++t) {
    const double log_s = t <= 60 ? 10.0 * t : 600.0 + 2.0 * (t - 60);
    last = progress.update(secondsToUtime(log_s), t);
    REQUIRE(last);
  }
  // 340 s of log left at the last 30 s' 2x: 170 s, not the 47 s the average 7.3x would give.
  CHECK(*last == "mapper: 660.0 / 1000.0 s of log (66 %), 7.3x real time, ETA 2 min 50 s");
  // Within the first 30 s the rate since the start is all there is.
  OfflineProgress early("mapper", 0, secondsToUtime(1000.0), 1.0);
  CHECK(*early.update(secondsToUtime(50.0), 5.0) == "mapper: 50.0 / 1000.0 s of log (5 %), 10.0x real time, ETA 1 min 35 s");
}

TEST_CASE("the summary gives messages, log seconds, wall seconds and times real time") {
  OfflineProgress progress("mapper", 0, secondsToUtime(48.0));
  CHECK(progress.summary(1234, secondsToUtime(48.0), 8.0) ==
        "mapper: offline done: 1234 messages, 48.0 s of log in 8.0 s of wall time, 6.0x real time");
  CHECK(progress.summary(0, 0, 0.0) == "mapper: offline done: 0 messages, 0.0 s of log in 0.0 s of wall time, 0.0x real time");
}

TEST_CASE("durations read in the largest units that matter") {
  CHECK(formatDuration(0.4) == "0 s");
  CHECK(formatDuration(59.4) == "59 s");
  CHECK(formatDuration(185) == "3 min 05 s");
  CHECK(formatDuration(7620) == "2 h 07 min");
  CHECK(formatDuration(-3) == "0 s");
}

TEST_CASE("the end of a log is read from its tail, past events larger than the first window") {
  const std::string path = (std::filesystem::temp_directory_path() / "cairn_offline_progress_test.lcmlog").string();
  {
    LogWriter writer(path);
    const std::vector<uint8_t> small(100, 7), big(3 << 20, 9);
    for (int i = 0; i < 1000; ++i) writer.write(1'000'000 + i * 1000, "SMALL", small.data(), small.size());
    writer.write(9'000'000, "BIG", big.data(), big.size());
  }
  CHECK(lastEventUtime(path) == Utime{9'000'000});
  { LogWriter empty(path); }
  CHECK_FALSE(lastEventUtime(path).has_value());
  std::filesystem::remove(path);
}

}  // namespace cairn::bus
