#pragma once

// Collects the messages of one import and writes them to an LCM log in stamp order
// (event time = message utime). A stamp a little earlier than the latest on its channel
// (within the reorder window; CARMEN loggers write some lines late) is kept and moved
// into place; one further back is garbage (wrapped or uninitialised) and is dropped.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cairn/static_transform_t.hpp"
#include "core/time.h"
#include "io/skips.h"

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

  template <class Msg> void add(const std::string& channel, const Msg& msg, const std::string& where) {
    addEncoded(channel, msg.utime, encodeMsg(msg), where);
  }
  void addEncoded(const std::string& channel, Utime utime, std::vector<uint8_t> data, const std::string& where);

  // The lidar mounting, written first on TF_STATIC and stamped with the first message's utime.
  void setMount(const cairn::static_transform_t& mount) { mount_ = mount; }
  const std::optional<cairn::static_transform_t>& mount() const { return mount_; }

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
  };

  Utime reorder_window_us_;
  std::vector<Event> events_;
  std::map<std::string, ChannelStats> channels_;
  std::optional<cairn::static_transform_t> mount_;
  io::Skips skips_;
  io::Skips not_imported_;
};

}  // namespace cairn::import
