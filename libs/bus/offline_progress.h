#pragma once

// How far an offline run has come: log time done of the total, how many times faster than
// real time, and when it will be done. The runtime (every process's offline mode) prints a
// line about once a second to a terminal, or with --progress to any stderr (a long run over a
// big log is not silent, and tests' and benches' captured output is not filled with it), and
// a summary at the end. Wall time is passed in, so the arithmetic and the wording are tested
// without clocks.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "core/time.h"

namespace cairn::bus {

class OfflineProgress {
 public:
  // log_end: the log time the run ends at, when known.
  OfflineProgress(std::string name, Utime log_start, std::optional<Utime> log_end, double interval_s = 1.0);

  // The progress line, when interval_s of wall time passed since the last one (or the start).
  // Its ETA goes by the rate of the last kRateWindowS of wall time once there is that much (a
  // mapper slows down as its graph grows; the rate since the start would promise too soon).
  std::optional<std::string> update(Utime log_now, double wall_s);
  // "mapper: 12.0 / 48.0 s of log (25 %), 6.0x real time, ETA 6 s": times real time since
  // the start; the ETA at that rate, or at the recent one update() keeps.
  std::string line(Utime log_now, double wall_s) const;
  static constexpr double kRateWindowS = 30.0;
  // "mapper: offline done: 1234 messages, 48.0 s of log in 8.0 s of wall time, 6.0x real time"
  std::string summary(int64_t messages, Utime log_now, double wall_s) const;

 private:
  std::string name_;
  Utime log_start_;
  std::optional<Utime> log_end_;
  double interval_s_;
  double last_line_s_ = 0.0;
  // (wall s, log time) at update()'s lines: the oldest within kRateWindowS and the newer ones.
  std::deque<std::pair<double, Utime>> recent_;
};

// "45 s", "3 min 05 s", "2 h 07 min".
std::string formatDuration(double seconds);

// The log time of the last event of an LCM log, read from its end (nullopt when none is found
// there), so that a run over it knows its total before it gets there.
std::optional<Utime> lastEventUtime(const std::string& path);

}  // namespace cairn::bus
