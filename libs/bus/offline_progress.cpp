#include "bus/offline_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "bus/log_file.h"

namespace cairn::bus {

OfflineProgress::OfflineProgress(std::string name, Utime log_start, std::optional<Utime> log_end, double interval_s)
    : name_(std::move(name)), log_start_(log_start), log_end_(log_end), interval_s_(interval_s) {}

std::optional<std::string> OfflineProgress::update(Utime log_now, double wall_s) {
  if (wall_s - last_line_s_ < interval_s_) return std::nullopt;
  last_line_s_ = wall_s;
  if (recent_.empty()) recent_.emplace_back(0.0, log_start_);
  while (recent_.size() > 1 && recent_[1].first <= wall_s - kRateWindowS) recent_.pop_front();
  const std::string text = line(log_now, wall_s);
  recent_.emplace_back(wall_s, log_now);
  return text;
}

std::string OfflineProgress::line(Utime log_now, double wall_s) const {
  const double done_s = std::max(0.0, utimeToSeconds(log_now - log_start_));
  const double speed = wall_s > 0 ? done_s / wall_s : 0.0;
  char text[256];
  if (!log_end_ || *log_end_ <= log_start_) {
    std::snprintf(text, sizeof text, "%s: %.1f s of log, %.1fx real time", name_.c_str(), done_s, speed);
    return text;
  }
  const double total_s = utimeToSeconds(*log_end_ - log_start_);
  const double left_s = std::max(0.0, total_s - done_s);
  double eta_speed = speed;
  if (!recent_.empty() && wall_s - recent_.front().first >= kRateWindowS) {
    eta_speed = utimeToSeconds(log_now - recent_.front().second) / (wall_s - recent_.front().first);
  }
  const std::string eta = eta_speed > 0 ? formatDuration(left_s / eta_speed) : "unknown";
  std::snprintf(text, sizeof text, "%s: %.1f / %.1f s of log (%.0f %%), %.1fx real time, ETA %s", name_.c_str(), done_s,
                total_s, std::min(100.0, 100.0 * done_s / total_s), speed, eta.c_str());
  return text;
}

std::string OfflineProgress::summary(int64_t messages, Utime log_now, double wall_s) const {
  const double done_s = std::max(0.0, utimeToSeconds(log_now - log_start_));
  char text[256];
  std::snprintf(text, sizeof text, "%s: offline done: %lld messages, %.1f s of log in %.1f s of wall time, %.1fx real time",
                name_.c_str(), static_cast<long long>(messages), done_s, wall_s, wall_s > 0 ? done_s / wall_s : 0.0);
  return text;
}

std::string formatDuration(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  char text[64];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%lld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld h %02lld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

std::optional<Utime> lastEventUtime(const std::string& path) {
  LogReader reader(path);
  // Events are rarely larger than a map; look further back if the tail holds no whole one.
  for (const int64_t window : {int64_t{1} << 20, int64_t{1} << 25}) {
    reader.seek(std::max<int64_t>(0, reader.fileSize() - window));
    std::optional<Utime> last;
    while (auto event = reader.next()) last = event->utime;
    if (last || window >= reader.fileSize()) return last;
  }
  return std::nullopt;
}

}  // namespace cairn::bus
