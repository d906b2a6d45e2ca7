#pragma once

// Collects the messages of one import and writes them to an LCM log in stamp order
// (event time = message utime). Stamps are judged per channel once the whole file is
// read: the longest run of messages whose stamps never go back (in file order) is the
// channel's time line; any other message is kept and moved into place when its stamp
// lies within the reorder window of the time line around it (CARMEN loggers write some
// lines late), and dropped and counted otherwise. So one corrupt stamp, far in the
// future or the past, loses only its own message, never the rest of the file.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cairn/static_transform_t.hpp"
#include "core/time.h"
#include "io/skips.h"
#include "plausible.h"

namespace cairn::import {

inline const char* kMountChannel = "TF_STATIC";

template <class Msg> std::vector<uint8_t> encodeMsg(const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

class ImportSink {
 public:
  explicit ImportSink(Utime reorder_window_us = 1000000) : reorder_window_us_(reorder_window_us) {}

  // Drops and counts a message with an implausible value (plausible.h).
  template <class Msg> void add(const std::string& channel, const Msg& msg, const std::string& where) {
    const std::string problem = implausible(msg);
    if (!problem.empty()) return dropImplausible(channel, where, problem);
    addEncoded(channel, msg.utime, encodeMsg(msg), where);
  }
  // For records found implausible before they became a message (e.g. a 1e308 range).
  void dropImplausible(const std::string& channel, const std::string& where, const std::string& problem);
  void addEncoded(const std::string& channel, Utime utime, std::vector<uint8_t> data, const std::string& where);

  // Judges the stamps (see above) and fills channels(); writeLog() calls it. Idempotent;
  // add no more messages after it.
  void finish();

  // The lidar mounting, written first on TF_STATIC and stamped with the first message's
  // utime; an implausible one is dropped and counted.
  void setMount(const cairn::static_transform_t& mount);
  const std::optional<cairn::static_transform_t>& mount() const { return mount_; }

  // Records dropped because a value is implausible (also among skips()).
  int64_t implausibleCount() const { return implausible_; }
  io::Skips& skips() { return skips_; }
  const io::Skips& skips() const { return skips_; }
  // Records that were read fine but have no bus channel (e.g. /tf), counted apart from damage.
  io::Skips& notImported() { return not_imported_; }
  const io::Skips& notImported() const { return not_imported_; }

  struct ChannelStats {
    int64_t messages = 0;
    Utime first = 0;     // earliest stamp
    Utime last = 0;      // latest stamp
    int64_t reordered = 0;
    Utime max_reorder_us = 0;
  };
  // After finish().
  const std::map<std::string, ChannelStats>& channels() const { return channels_; }
  Utime reorderWindow() const { return reorder_window_us_; }
  Utime firstUtime() const;
  Utime lastUtime() const;

  // Throws std::runtime_error naming the file when it cannot be written.
  void writeLog(const std::string& path);

 private:
  struct Event {
    Utime utime;
    std::string channel;
    std::vector<uint8_t> data;
    std::string where;
    bool keep = true;
  };
  void judgeStamps(const std::string& channel, const std::vector<size_t>& in_file_order);

  Utime reorder_window_us_;
  std::vector<Event> events_;
  bool finished_ = false;
  int64_t implausible_ = 0;
  std::map<std::string, ChannelStats> channels_;
  std::optional<cairn::static_transform_t> mount_;
  io::Skips skips_;
  io::Skips not_imported_;
};

}  // namespace cairn::import
