#pragma once

// Reading and writing LCM log files (the format of lcm-logger and lcm-logplayer):
// per event a big-endian header {sync 0xEDA1DA01, event number, utime, channel
// length, data length} followed by the channel name and the data.
//
// The reader never stops at damage it can step over: garbage between events is
// skipped up to the next sync word, and a truncated last event ends the log. Both are
// counted and described with their byte offset.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <limits>

#include "bus/lcm_schema.h"
#include "bus/lcm_walker.h"
#include "core/time.h"

namespace cairn::bus {

struct LogEvent {
  int64_t event_number = 0;
  Utime utime = 0;
  std::string channel;
  std::vector<uint8_t> data;
};

// Decodes the message of an event read straight from a log (a map, poses or scans a tool
// reads from a file, not through a bus subscription), with the input guard's schema walk
// first, as Bus does before every typed handler: the generated decode sizes an array by its
// count before it looks at the bytes, so a 42-byte laser_scan_t claiming 10^8 beams would
// allocate 400 MB. False when the bytes are not exactly one well-formed Msg.
template <class Msg> bool decodeEvent(const std::vector<uint8_t>& data, Msg* msg) {
  if (data.size() > static_cast<size_t>(std::numeric_limits<int>::max())) return false;
  if (walkLcm(LcmSchemas::cairn(), data.data(), data.size()).malformed) return false;
  const int size = static_cast<int>(data.size());
  return msg->decode(data.data(), 0, size) == size;
}

class LogReader {
 public:
  // Throws std::runtime_error when the file cannot be opened.
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  // The next intact event, or nullopt at the end of the file.
  std::optional<LogEvent> next();
  // Reads on from a byte offset, e.g. one that offset() gave before a next() (log playback).
  void seek(int64_t offset);

  const std::string& path() const { return path_; }
  int64_t offset() const { return offset_; }
  int64_t fileSize() const { return file_size_; }
  int64_t skippedBytes() const { return skipped_bytes_; }
  // One line per problem met so far: "FILE: byte OFFSET: what".
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  bool readExact(void* out, size_t n);
  void problem(int64_t at, const std::string& what);

  std::string path_;
  std::FILE* file_ = nullptr;
  int64_t offset_ = 0;
  int64_t file_size_ = 0;
  int64_t skipped_bytes_ = 0;
  std::vector<std::string> problems_;
};

class LogWriter {
 public:
  // Throws std::runtime_error when the file cannot be created.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // Event numbers are assigned in write order, as lcm-logger does.
  void write(Utime utime, const std::string& channel, const void* data, size_t size);
  void flush();
  // flush() and fdatasync(): what is written survives a crash of the machine too.
  void sync();
  int64_t eventsWritten() const { return next_event_; }
  int64_t bytesWritten() const { return bytes_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  int64_t next_event_ = 0;
  int64_t bytes_ = 0;
};

}  // namespace cairn::bus
