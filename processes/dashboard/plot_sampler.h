#pragma once

// The samples behind the page's Plot panel: each page picks (channel, field path) pairs;
// every message on a picked channel is walked once (message_paths.h) and the picked
// values, stamped with the message's own utime (or its arrival when it has none), go to
// that page in one frame per flush.

#include <cstdint>
#include <map>
#include <tuple>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/time.h"

namespace cairn::dashboard {

struct SeriesKey {
  std::string channel;
  std::string path;
  bool operator<(const SeriesKey& o) const { return std::tie(channel, path) < std::tie(o.channel, o.path); }
};

class PlotSampler {
 public:
  explicit PlotSampler(size_t max_series_per_session, size_t max_pending_samples = 4000)
      : max_series_(max_series_per_session), max_pending_(max_pending_samples) {}

  // `type_name` is the channel's cairn type ("" when unknown yet). False with *error
  // for a path that is not one numeric field of it, or one series too many.
  bool add(uint64_t session, const SeriesKey& key, const std::string& type_name, std::string* error);
  void remove(uint64_t session, const SeriesKey& key);
  // Forgets a session; returns the series it had (to carry them into another view).
  std::vector<SeriesKey> removeSession(uint64_t session);
  bool wants(const std::string& channel) const { return channels_.count(channel) > 0; }

  // A message on a channel; walked only when some series plots that channel.
  void onMessage(const std::string& channel, Utime recv_utime, const void* data, int size);
  // Per session, a "plot" frame with the samples since the last call.
  std::vector<std::pair<uint64_t, std::string>> takeFrames();

 private:
  struct Series {
    std::vector<double> ts, vs;  // seconds, values
    long dropped = 0;
  };
  size_t max_series_, max_pending_;
  std::map<uint64_t, std::map<SeriesKey, Series>> sessions_;
  std::map<std::string, int> channels_;  // series per channel
};

}  // namespace cairn::dashboard
