#include "import_sink.h"

#include <algorithm>
#include <limits>

#include "bus/log_file.h"
#include "io/time_line.h"

namespace cairn::import {
void ImportSink::addEncoded(const std::string& channel, Utime utime, std::vector<uint8_t> data,
                            const std::string& where) {
  events_.push_back({utime, channel, std::move(data), where});
}

void ImportSink::dropImplausible(const std::string& channel, const std::string& where, const std::string& problem) {
  ++implausible_;
  skips_.add("implausible value on " + channel, where, problem);
}

void ImportSink::setMount(const cairn::static_transform_t& mount) {
  const std::string problem = implausible(mount);
  if (!problem.empty()) return dropImplausible(kMountChannel, "the lidar mount", problem);
  mount_ = mount;
}

void ImportSink::judgeStamps(const std::string& channel, const std::vector<size_t>& in_file_order) {
  std::vector<Utime> stamps;
  stamps.reserve(in_file_order.size());
  for (size_t e : in_file_order) stamps.push_back(events_[e].utime);
  const std::vector<size_t> line = io::longestNonDecreasing(stamps);
  ChannelStats& stats = channels_[channel];
  size_t next_on_line = 0;  // index into `line` of the first time-line message at or after i
  for (size_t i = 0; i < stamps.size(); ++i) {
    if (next_on_line < line.size() && line[next_on_line] == i) {
      ++next_on_line;
      continue;
    }
    const Utime before = next_on_line > 0 ? stamps[line[next_on_line - 1]] : std::numeric_limits<Utime>::min();
    const Utime after = next_on_line < line.size() ? stamps[line[next_on_line]] : std::numeric_limits<Utime>::max();
    const Utime t = stamps[i];
    Event& event = events_[in_file_order[i]];
    // Within the window of the time line around it: late (or early) but real.
    const bool late_ok = before == std::numeric_limits<Utime>::min() || t >= before - reorder_window_us_;
    const bool early_ok = after == std::numeric_limits<Utime>::max() || t <= after + reorder_window_us_;
    if (late_ok && early_ok) {
      // Off the time line by this much: behind the message before, or ahead of the one after.
      const Utime off = std::max(before == std::numeric_limits<Utime>::min() ? 0 : before - t,
                                 after == std::numeric_limits<Utime>::max() ? 0 : t - after);
      if (off > 0) {
        ++stats.reordered;
        stats.max_reorder_us = std::max(stats.max_reorder_us, off);
      }
      continue;
    }
    event.keep = false;
    const std::string neighbour = late_ok ? "after the next stamp " + std::to_string(after)
                                          : "before the previous stamp " + std::to_string(before);
    skips_.add("stamp out of order on " + channel, event.where,
               std::to_string(t) + " us is more than the reorder window " + neighbour + " us");
  }
}

void ImportSink::finish() {
  if (finished_) return;
  finished_ = true;
  std::map<std::string, std::vector<size_t>> by_channel;
  for (size_t e = 0; e < events_.size(); ++e) by_channel[events_[e].channel].push_back(e);
  for (const auto& [channel, indices] : by_channel) judgeStamps(channel, indices);
  events_.erase(std::remove_if(events_.begin(), events_.end(), [](const Event& e) { return !e.keep; }), events_.end());
  for (const Event& event : events_) {
    auto [it, is_new] = channels_.try_emplace(event.channel);
    ChannelStats& stats = it->second;
    if (is_new || stats.messages == 0) stats.first = stats.last = event.utime;
    stats.first = std::min(stats.first, event.utime);
    stats.last = std::max(stats.last, event.utime);
    ++stats.messages;
  }
  // A channel whose every message was dropped has no stats to show.
  for (auto it = channels_.begin(); it != channels_.end();) it = it->second.messages == 0 ? channels_.erase(it) : std::next(it);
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
  finish();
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
