#pragma once

// What log playback needs to seek in an LCM log without reading it all again: once a
// second of log time, a checkpoint with the byte offset reached and, per channel, the
// offset of its last event before it. Seeking to t then replays each channel's latest
// message (the map, the path, the pose ...) and at most a second of events. The index
// grows with the log's duration and channel count, not with its size.

#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/time.h"

namespace cairn::dashboard {

struct LogIndex {
  struct Checkpoint {
    Utime utime = 0;
    int64_t offset = 0;                 // of the first event at or after utime
    std::vector<int64_t> last_offsets;  // per channel (index into channels), -1: none yet
  };
  Utime start_utime = 0;
  Utime end_utime = 0;
  int64_t events = 0;
  std::vector<std::string> channels;
  std::vector<std::string> types;  // the cairn type of each channel's first message, or ""
  std::vector<Checkpoint> checkpoints;
  std::vector<std::string> problems;  // damage the reader stepped over

  // Reads the whole log; `progress` (0..1) is updated as it goes, `cancel` stops it
  // (returning what was read). Throws std::runtime_error when the log cannot be read.
  static LogIndex build(const std::string& path, std::atomic<double>* progress, const std::atomic<bool>* cancel,
                        double checkpoint_period_s = 1.0, size_t max_channels = 512);
  // The last checkpoint at or before t (the first one when t is before it).
  const Checkpoint& checkpointAt(Utime t) const;
};

}  // namespace cairn::dashboard
