#pragma once

// Reading what a process wrote: the messages of one channel in an LCM log.

#include <filesystem>
#include <string>
#include <vector>

#include "bus/log_file.h"

namespace cairn::testing {

// Every message on `channel` that decodes as Msg, in log order; others are skipped.
template <class Msg> std::vector<Msg> logMessages(const std::string& log, const std::string& channel) {
  std::vector<Msg> out;
  bus::LogReader reader(log);
  while (auto event = reader.next()) {
    Msg msg;
    if (event->channel == channel && msg.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0) {
      out.push_back(msg);
    }
  }
  return out;
}

// Whether the log exists and has a message on `channel` (a recorder is ready once a probe
// published on the bus shows up in its file).
inline bool logHasChannel(const std::string& log, const std::string& channel) {
  if (!std::filesystem::exists(log)) return false;
  bus::LogReader reader(log);
  while (auto event = reader.next()) {
    if (event->channel == channel) return true;
  }
  return false;
}

}  // namespace cairn::testing
