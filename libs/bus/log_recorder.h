#pragma once

// What the logger does with every message it hears: writes it, in order, to LCM log files
// (the format lcm-logplayer replays). A writer thread does the writing, so a slow disk or
// an fdatasync never holds up the receiving; the events not yet written are bounded in
// bytes, and beyond that bound an event is dropped and counted rather than held.
//
// File names as lcm-logger makes them: PATH as given (refused when it exists, unless
// forced), or with `increment` PATH.00, PATH.01, ... (the first that does not exist, so a
// file is never overwritten), a new one whenever the current one passes split_mb. PATH may
// be a strftime pattern (local time when each file is opened).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/time.h"

namespace cairn::bus {

class LogWriter;

struct LogRecorderOptions {
  std::string path;
  bool use_strftime = false;
  bool increment = false;
  bool force = false;             // overwrite PATH (without increment)
  double split_mb = 0.0;          // with increment: a new file past this size; 0 never
  double max_unwritten_mb = 100.0;
  double flush_interval_s = 0.1;  // flush and fdatasync at most this often; 0 after every event
};
// Throws options::Error naming the first bad field.
void validate(const LogRecorderOptions& options);

struct LogRecorderCounts {
  int64_t recorded = 0;          // handed over and queued
  int64_t written = 0;           // in a file
  int64_t dropped_backlog = 0;   // not queued: the unwritten backlog was full
  int64_t dropped_write = 0;     // lost to a failed write (and every event after it)
  int64_t unwritten_bytes = 0;   // queued, not yet written
  int64_t max_unwritten_bytes = 0;
  int64_t bytes_in_files = 0;    // over every file
  int files = 0;
  std::string file;              // the current file
  std::string write_error;       // the first write that failed (the recorder stops writing)
};

class LogRecorder {
 public:
  // Opens the first file; throws std::runtime_error when it cannot (or exists and may not
  // be overwritten), options::Error for bad options.
  explicit LogRecorder(LogRecorderOptions options);
  // Writes whatever is queued, then closes.
  ~LogRecorder();
  LogRecorder(const LogRecorder&) = delete;
  LogRecorder& operator=(const LogRecorder&) = delete;

  // Queues one event for writing; false when it was dropped (backlog full, or writing failed).
  bool record(Utime utime, const std::string& channel, const void* data, size_t size);
  // Writes everything queued so far and flushes it to the file (tests, shutdown).
  void drain();
  LogRecorderCounts counts() const;

 private:
  struct Event {
    Utime utime;
    std::string channel;
    std::vector<uint8_t> data;
  };
  // What an event holds in memory while it waits, about.
  static int64_t costOf(const Event& event) { return static_cast<int64_t>(event.channel.size() + event.data.size() + 64); }
  void openNext();  // writer thread (and constructor): the next file
  void writeLoop();
  std::string nextPath();

  const LogRecorderOptions options_;
  std::unique_ptr<LogWriter> writer_;  // writer thread only, after construction
  int next_increment_ = 0;
  std::string prefix_;
  Utime last_flush_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable wake_writer_;
  std::condition_variable written_;
  std::deque<Event> queue_;
  bool stopping_ = false;
  bool writing_ = false;  // the writer holds events taken from the queue
  bool sync_requested_ = false;
  LogRecorderCounts counts_;
  std::thread thread_;
};

}  // namespace cairn::bus
