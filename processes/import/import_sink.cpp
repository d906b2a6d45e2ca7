#include "import_sink.h"

#include <algorithm>
#include <limits>

#include "bus/log_file.h"

namespace cairn::import {

void ImportSink::addEncoded(const std::string& channel, Utime utime, std::vector<uint8_t> data,
                            const std::string& where) {
  auto [it, is_new] = channels_.try_emplace(channel);
  ChannelStats& stats = it->second;
  if (is_new) stats.first = stats.last = utime;
  if (utime < stats.last - reorder_window_us_) {
    skips_.add("non-monotonic timestamp on " + channel,
               where, std::to_string(utime) + " us is more than the reorder window before " +
                   std::to_string(stats.last) + " us");
    return;
  }
  if (utime < stats.last) {
    ++stats.reordered;
    stats.max_reorder_us = std::max(stats.max_reorder_us, stats.last - utime);
  }
  stats.first = std::min(stats.first, utime);
  stats.last = std::max(stats.last, utime);
  ++stats.messages;
  events_.push_back({utime, channel, std::move(data)});
}

Utime ImportSink::firstUtime() const {
  Utime first = std::numeric_limits<Utime>::max();
  for (const auto& [channel, stats] : channels_) first = std::min(first, stats.first);
  return channels_.empty() ? 0 : first;
}

Utime ImportSink::lastUtime() const {
  Utime last = std::numeric_limits<Utime>::min();
  for (const auto& [channel, stats] : channels_) last = std::max(last, stats.last);
  return channels_.empty() ? 0 : last;
}

void ImportSink::writeLog(const std::string& path) {
  std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) { return a.utime < b.utime; });
  bus::LogWriter writer(path);
  if (mount_) {
    cairn::static_transform_t mount = *mount_;
    mount.utime = firstUtime();
    const std::vector<uint8_t> bytes = encodeMsg(mount);
    writer.write(mount.utime, kMountChannel, bytes.data(), bytes.size());
  }
  for (const auto& event : events_) writer.write(event.utime, event.channel, event.data.data(), event.data.size());
  writer.flush();
}

}  // namespace cairn::import
