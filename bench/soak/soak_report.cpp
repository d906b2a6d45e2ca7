#include "soak_report.h"

#include <algorithm>
#include <cstdio>

#include "bus/grid_conversion.h"
#include "bus/log_file.h"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "load_messages.h"

namespace cairn::soak {
namespace {

template <class Msg> bool decode(const bus::LogEvent& event, Msg* msg) { return bus::decodeEvent(event.data, msg); }

long median(std::vector<long> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// RSS samples of one process within [from, to).
std::vector<long> window(const std::vector<RssSample>& samples, Utime from, Utime to, int* pid) {
  std::vector<long> out;
  for (const RssSample& s : samples) {
    if (s.utime >= from && s.utime < to) {
      out.push_back(s.rss_bytes);
      *pid = s.pid;
    }
  }
  return out;
}

RssRow rssRow(const std::string& name, const std::vector<RssSample>& samples, Utime start, Utime end, double warmup_s) {
  RssRow row;
  row.process = name;
  const Utime warm = start + secondsToUtime(warmup_s);
  int warm_pid = 0, end_pid = 0;
  row.warm_bytes = median(window(samples, warm, warm + 30'000'000, &warm_pid));
  row.end_bytes = median(window(samples, end - 30'000'000, end, &end_pid));
  row.same_process = warm_pid != 0 && warm_pid == end_pid;
  if (row.warm_bytes > 0) row.growth = static_cast<double>(row.end_bytes) / static_cast<double>(row.warm_bytes) - 1.0;
  // Each lifetime (one pid) long enough to judge on its own.
  std::map<int, std::vector<RssSample>> lifetimes;
  for (const RssSample& s : samples) lifetimes[s.pid].push_back(s);
  for (const auto& [pid, life] : lifetimes) {
    if (life.empty() || life.back().utime - life.front().utime < 240'000'000) continue;
    int ignored = 0;
    const long first = median(window(life, life.front().utime + 60'000'000, life.front().utime + 90'000'000, &ignored));
    const long last = median(window(life, life.back().utime - 30'000'000, life.back().utime + 1, &ignored));
    if (first > 0) row.worst_lifetime_growth = std::max(row.worst_lifetime_growth, static_cast<double>(last) / first - 1.0);
  }
  return row;
}

// Counts, per channel and publisher lifetime (STATUS_<NAME> with one pid), what was
// published while the logger recorded against what the log holds: between the first and
// the last status of the lifetime in the log, the growth of its published counter minus
// the channel's events logged in between. Approximate: a message counted before a status
// was sent can reach the log after it (the load channels are counted exactly instead).
class LossCounter {
 public:
  void onEvent(const bus::LogEvent& event) { events_[event.channel].push_back(event.utime); }

  void onStatus(const process_status_t& status, Utime logged_at) {
    const std::string key = status.name + "#" + std::to_string(status.pid);
    for (const auto& c : status.channels) {
      if (c.published <= 0 || c.channel.rfind("STATUS_", 0) == 0) continue;
      Lifetime& life = lifetimes_[c.channel][key];
      life.publisher = status.name;
      if (life.first_at == 0) {
        life.first_at = logged_at;
        life.first_published = c.published;
      }
      life.last_at = logged_at;
      life.last_published = c.published;
    }
  }

  std::vector<ChannelLoss> rows() const {
    std::vector<ChannelLoss> out;
    for (const auto& [channel, lives] : lifetimes_) {
      ChannelLoss row;
      row.channel = channel;
      const auto it = events_.find(channel);
      for (const auto& [key, life] : lives) {
        const int64_t published = life.last_published - life.first_published;
        int64_t logged = 0;
        if (it != events_.end()) {
          const auto& t = it->second;
          logged = std::upper_bound(t.begin(), t.end(), life.last_at) - std::upper_bound(t.begin(), t.end(), life.first_at);
        }
        row.publisher = life.publisher;
        row.published += published;
        row.logged += logged;
        row.lost += std::max<int64_t>(0, published - logged);
        ++row.lifetimes;
      }
      out.push_back(row);
    }
    return out;
  }

 private:
  struct Lifetime {
    std::string publisher;
    Utime first_at = 0, last_at = 0;
    int64_t first_published = 0, last_published = 0;
  };
  std::map<std::string, std::vector<Utime>> events_;
  std::map<std::string, std::map<std::string, Lifetime>> lifetimes_;
};

}  // namespace

void Live::onDeputy(Utime now, const pm_deputy_info_t& info) {
  if (start_ == 0) start_ = now;
  for (const auto& c : info.commands) {
    pids_[c.name] = c.pid;
    restarts_[c.name] = c.restarts;
    if (c.pid > 0 && c.rss_bytes > 0) rss_[c.name].push_back({now, c.pid, static_cast<long>(c.rss_bytes)});
  }
}

int Live::pidOf(const std::string& name) const {
  const auto it = pids_.find(name);
  return it == pids_.end() ? 0 : it->second;
}

Report analyze(const std::string& log_path, const Live& live, const std::map<std::string, int64_t>& load_sent, double warmup_s,
               Utime end, double checkpoint_every_s) {
  Report report;
  report.duration_s = utimeToSeconds(end - live.start());
  LoadLedger ledger;
  for (const auto& [channel, count] : load_sent) ledger.sent(channel, count);
  report.kills = static_cast<int>(live.kills().size());
  report.restarts = live.restarts();
  LossCounter losses;
  std::vector<std::pair<Utime, int>> nodes;   // SLAM_STATUS
  std::vector<std::pair<Utime, long>> cells;  // known cells of each MAP
  bus::LogReader reader(log_path);
  while (auto event = reader.next()) {
    losses.onEvent(*event);
    if (event->channel.rfind("STATUS_", 0) == 0) {
      process_status_t status;
      if (decode(*event, &status)) losses.onStatus(status, event->utime);
    } else if (isLoadChannel(event->channel)) {
      ledger.logged(event->channel, loadNumber(event->channel, event->data));
    } else if (event->channel == "SLAM_STATUS") {
      slam_status_t status;
      if (decode(*event, &status)) nodes.emplace_back(event->utime, status.num_nodes);
    } else if (event->channel == "MAP") {
      occupancy_grid_t grid;
      std::vector<int8_t> data;
      std::string error;
      if (decode(*event, &grid) && bus::gridCells(grid, &data, &error)) {
        cells.emplace_back(event->utime, static_cast<long>(std::count_if(data.begin(), data.end(), [](int8_t c) { return c >= 0; })));
      }
    }
  }
  report.channels = losses.rows();
  report.load = ledger.rows();
  for (const auto& [name, samples] : live.rss()) report.rss.push_back(rssRow(name, samples, live.start(), end, warmup_s));
  // Each mapper kill: the map before, one checkpoint period before, and in the next run.
  const auto lastBefore = [](const auto& series, Utime t) {
    typename std::decay_t<decltype(series)>::value_type::second_type value{};
    for (const auto& [at, v] : series) {
      if (at < t) value = v;
    }
    return value;
  };
  const auto firstAfter = [](const auto& series, Utime t) {
    for (const auto& [at, v] : series) {
      if (at > t) return v;
    }
    return typename std::decay_t<decltype(series)>::value_type::second_type{};
  };
  for (const auto& [at, name] : live.kills()) {
    if (name != "mapper") continue;
    MapperKill k;
    k.at_s = utimeToSeconds(at - live.start());
    k.nodes_before = lastBefore(nodes, at);
    k.nodes_checkpoint = lastBefore(nodes, at - secondsToUtime(checkpoint_every_s + 1.0));
    k.nodes_after = firstAfter(nodes, at + 500'000);
    k.cells_before = lastBefore(cells, at);
    k.cells_after = firstAfter(cells, at + 500'000);
    report.mapper_kills.push_back(k);
  }
  return report;
}

bool Report::ok() const {
  if (load.empty()) return false;
  for (const LoadChannelRow& c : load) {
    if (c.lost > 0 || c.unknown > 0) return false;
  }
  for (const MapperKill& k : mapper_kills) {
    if (!k.continued()) return false;
  }
  for (const RssRow& r : rss) {
    if (r.same_process && r.growth > 0.10) return false;
  }
  return true;
}

void print(const Report& r) {
  int64_t sent = 0, lost = 0;
  for (const LoadChannelRow& c : r.load) {
    sent += c.sent;
    lost += c.lost;
  }
  std::printf("soak: %.0f s, %d kills; load at %.0f msg/s: %ld sent, %ld lost\n\n", r.duration_s, r.kills,
              r.duration_s > 0 ? static_cast<double>(sent) / r.duration_s : 0.0, static_cast<long>(sent), static_cast<long>(lost));
  std::printf("Load, exact (each message numbered):\n\n"
              "| channel | sent | before the logger subscribed | logged | lost | duplicates | not sent | missing numbers |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const LoadChannelRow& c : r.load) {
    std::string gaps;
    for (size_t i = 0; i < c.gaps.size() && i < 8; ++i) {
      const SeqRange& g = c.gaps[i];
      gaps += (i ? ", " : "") + std::to_string(g.first) + (g.size() > 1 ? "-" + std::to_string(g.last) : "");
    }
    if (c.gaps.size() > 8) gaps += ", ... (" + std::to_string(c.gaps.size()) + " ranges)";
    std::printf("| %s | %ld | %ld | %ld | %ld | %ld | %ld | %s |\n", c.channel.c_str(), static_cast<long>(c.sent),
                static_cast<long>(c.before_logger), static_cast<long>(c.logged), static_cast<long>(c.lost),
                static_cast<long>(c.duplicates), static_cast<long>(c.unknown), gaps.empty() ? "none" : gaps.c_str());
  }
  std::printf("\nThe stack's channels, publishers' counters against the log (approximate, not judged):\n\n"
              "| channel | publisher | runs | published | logged | lost |\n|---|---|---|---|---|---|\n");
  for (const ChannelLoss& c : r.channels) {
    std::printf("| %s | %s | %d | %ld | %ld | %ld |\n", c.channel.c_str(), c.publisher.c_str(), c.lifetimes,
                static_cast<long>(c.published), static_cast<long>(c.logged), static_cast<long>(c.lost));
  }
  std::printf("\n| process | restarts | RSS after warm-up | RSS at the end | growth | same process | worst 4-min+ run |\n"
              "|---|---|---|---|---|---|---|\n");
  for (const RssRow& row : r.rss) {
    const auto it = r.restarts.find(row.process);
    std::printf("| %s | %d | %.1f MB | %.1f MB | %+.1f %% | %s | %+.1f %% |\n", row.process.c_str(),
                it == r.restarts.end() ? 0 : it->second, row.warm_bytes / 1e6, row.end_bytes / 1e6, 100.0 * row.growth,
                row.same_process ? "yes" : "no", 100.0 * row.worst_lifetime_growth);
  }
  std::printf("\n| mapper killed at | nodes before | one checkpoint before | nodes after restart | map cells before / after | continued |\n"
              "|---|---|---|---|---|---|\n");
  for (const MapperKill& k : r.mapper_kills) {
    std::printf("| %.0f s | %d | %d | %d | %ld / %ld | %s |\n", k.at_s, k.nodes_before, k.nodes_checkpoint, k.nodes_after,
                k.cells_before, k.cells_after, k.continued() ? "yes" : "NO");
  }
  std::printf("\n%s\n", r.ok() ? "soak: ok" : "soak: FAILED");
}

nlohmann::json toJson(const Report& r) {
  nlohmann::json j;
  j["duration_s"] = r.duration_s;
  j["kills"] = r.kills;
  for (const LoadChannelRow& c : r.load) {
    nlohmann::json gaps = nlohmann::json::array();
    for (size_t i = 0; i < c.gaps.size() && i < 1000; ++i) gaps.push_back({c.gaps[i].first, c.gaps[i].last});
    j["load"].push_back({{"channel", c.channel}, {"sent", c.sent}, {"before_logger", c.before_logger}, {"logged", c.logged},
                         {"lost", c.lost}, {"duplicates", c.duplicates}, {"not_sent", c.unknown}, {"gap_ranges", c.gaps.size()},
                         {"gaps", gaps}});
  }
  for (const ChannelLoss& c : r.channels) {
    j["channels_approximate"].push_back({{"channel", c.channel}, {"publisher", c.publisher}, {"runs", c.lifetimes},
                             {"published", c.published}, {"logged", c.logged}, {"lost", c.lost}});
  }
  for (const RssRow& row : r.rss) {
    j["rss"].push_back({{"process", row.process}, {"warm_bytes", row.warm_bytes}, {"end_bytes", row.end_bytes},
                        {"growth", row.growth}, {"same_process", row.same_process},
                        {"worst_lifetime_growth", row.worst_lifetime_growth}});
  }
  for (const MapperKill& k : r.mapper_kills) {
    j["mapper_kills"].push_back({{"at_s", k.at_s}, {"nodes_before", k.nodes_before}, {"nodes_checkpoint", k.nodes_checkpoint},
                                 {"nodes_after", k.nodes_after}, {"cells_before", k.cells_before},
                                 {"cells_after", k.cells_after}, {"continued", k.continued()}});
  }
  j["restarts"] = r.restarts;
  j["ok"] = r.ok();
  return j;
}

}  // namespace cairn::soak
