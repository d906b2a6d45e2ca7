#pragma once

// Per-channel traffic as lcm-spy shows it: message rate and bandwidth over the last
// window, age of the last message, and totals. At most max_channels channels get a row of
// their own (the bus keeps as many); traffic on any further one, such as a publisher
// inventing channel names, is summed in one "(other channels)" row, so that the meter's
// memory stays bounded whatever is on the bus.

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "core/time.h"

namespace cairn::dashboard {

struct ChannelRow {
  std::string channel;
  std::string type;  // the cairn type of its last message, "" when not one
  long count = 0;
  double rate_hz = 0.0;
  double bandwidth_kbps = 0.0;
  double age_s = 0.0;
};

class ChannelMeter {
 public:
  static constexpr size_t kMaxChannels = 512;
  static constexpr const char* kOtherChannels = "(other channels)";
  explicit ChannelMeter(double window_s = 2.0, size_t max_channels = kMaxChannels)
      : window_us_(secondsToUtime(window_s)), max_channels_(max_channels) {}
  void add(const std::string& channel, Utime utime, int bytes, const std::string& type = "");
  std::vector<ChannelRow> rows(Utime now) const;
  std::string typeOf(const std::string& channel) const {
    const auto c = channels_.find(channel);
    return c == channels_.end() ? "" : c->second.type;
  }

 private:
  struct Sample {
    Utime utime;
    int bytes;
  };
  struct Channel {
    long count = 0;
    Utime last = 0;
    std::string type;
    std::deque<Sample> recent;
  };
  Utime window_us_;
  size_t max_channels_;
  std::map<std::string, Channel> channels_;
};

}  // namespace cairn::dashboard
