#include "channel_meter.h"

namespace cairn::dashboard {

void ChannelMeter::add(const std::string& channel, Utime utime, int bytes, const std::string& type) {
  auto it = channels_.find(channel);
  if (it == channels_.end()) {
    // Rows of their own for max_channels - 1 channels, and one for all the others.
    const size_t own = channels_.size() - channels_.count(kOtherChannels);
    it = channels_.try_emplace(own + 1 < max_channels_ ? channel : std::string(kOtherChannels)).first;
  }
  Channel& c = it->second;
  ++c.count;
  c.type = it->first == kOtherChannels ? "" : type;
  c.last = utime;
  c.recent.push_back({utime, bytes});
  while (!c.recent.empty() && c.recent.front().utime < utime - window_us_) c.recent.pop_front();
}

std::vector<ChannelRow> ChannelMeter::rows(Utime now) const {
  std::vector<ChannelRow> rows;
  const double window_s = utimeToSeconds(window_us_);
  for (const auto& [name, c] : channels_) {
    ChannelRow row;
    row.channel = name;
    row.type = c.type;
    row.count = c.count;
    row.age_s = utimeToSeconds(now - c.last);
    long bytes = 0, n = 0;
    for (const Sample& s : c.recent) {
      if (s.utime >= now - window_us_) {
        bytes += s.bytes;
        ++n;
      }
    }
    row.rate_hz = static_cast<double>(n) / window_s;
    row.bandwidth_kbps = static_cast<double>(bytes) / 1000.0 / window_s;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace cairn::dashboard
