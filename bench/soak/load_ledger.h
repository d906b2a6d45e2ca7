#pragma once

// The soak's load, counted exactly. The load generator numbers the messages of each load
// channel 0, 1, 2, ... (load_messages.h puts the number into the message); the ledger
// takes how many it sent per channel and every number found in the logger's log, and
// lists per channel exactly which numbers the log lacks, as ranges. Numbers below the
// first one logged are those sent before the logger subscribed: listed apart, not lost.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cairn::soak {

struct SeqRange {
  int64_t first = 0, last = 0;  // inclusive
  int64_t size() const { return last - first + 1; }
  bool operator==(const SeqRange& o) const { return first == o.first && last == o.last; }
};

struct LoadChannelRow {
  std::string channel;
  int64_t sent = 0;
  int64_t logged = 0;          // distinct numbers in the log
  int64_t before_logger = 0;   // numbers below the first logged
  int64_t lost = 0;            // sent, after the first logged, and not in the log
  int64_t duplicates = 0;      // a number logged more than once
  int64_t unknown = 0;         // a number that was never sent (or not a number at all)
  std::vector<SeqRange> gaps;  // the lost numbers, as ranges, in order
};

class LoadLedger {
 public:
  void sent(const std::string& channel, int64_t count) { sent_[channel] = count; }
  // A load message found in the log; seq < 0 for one whose number could not be read.
  void logged(const std::string& channel, int64_t seq) { logged_[channel].push_back(seq); }
  // One row per channel sent or logged, by channel name.
  std::vector<LoadChannelRow> rows() const;

 private:
  std::map<std::string, int64_t> sent_;
  std::map<std::string, std::vector<int64_t>> logged_;
};

}  // namespace cairn::soak
