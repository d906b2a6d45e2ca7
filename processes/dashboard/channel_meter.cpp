#include "channel_meter.h"

namespace cairn::dashboard {

void ChannelMeter::add(const std::string& channel, Utime utime, int bytes, const std::string& type) {
  Channel& c = channels_[channel];
  ++c.count;
  c.type = type;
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
