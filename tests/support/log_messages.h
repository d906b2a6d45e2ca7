#pragma once

// Reading what a process wrote: the messages of one channel in an LCM log.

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

}  // namespace cairn::testing
