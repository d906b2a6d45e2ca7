#pragma once

// What cairn-bench-soak saw live (procman's view of its commands, the kills) and what it
// finds in the logger's log afterwards.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cairn/pm_deputy_info_t.hpp"
#include "core/time.h"
#include "load_ledger.h"

namespace cairn::soak {

struct RssSample {
  Utime utime;
  int pid;
  long rss_bytes;
};

class Live {
 public:
  void onDeputy(Utime now, const pm_deputy_info_t& info);
  void onKill(Utime now, const std::string& name) { kills_.push_back({now, name}); }
  int pidOf(const std::string& name) const;
  const std::vector<std::pair<Utime, std::string>>& kills() const { return kills_; }
  const std::map<std::string, std::vector<RssSample>>& rss() const { return rss_; }
  const std::map<std::string, int>& restarts() const { return restarts_; }
  Utime start() const { return start_; }

 private:
  Utime start_ = 0;
  std::map<std::string, int> pids_, restarts_;
  std::map<std::string, std::vector<RssSample>> rss_;
  std::vector<std::pair<Utime, std::string>> kills_;
};

// A channel of the stack: its publisher's counter against the log. Approximate (a message
// counted before a status was sent can be logged after it), so it is shown, not judged.
struct ChannelLoss {
  std::string channel, publisher;
  int64_t published = 0;  // while the logger recorded: counter growth between a lifetime's first and last logged status
  int64_t logged = 0;     // the channel's events logged over the same spans
  int64_t lost = 0;       // published but not in the log, summed over lifetimes
  int lifetimes = 0;
};

struct RssRow {
  std::string process;
  long warm_bytes = 0, end_bytes = 0;  // median over 30 s after warm-up, and over the last 30 s
  bool same_process = false;           // not restarted in between: the growth is meaningful
  double growth = 0.0;                  // end / warm - 1
  double worst_lifetime_growth = 0.0;   // over lifetimes of at least 4 min: end / (start + 60 s) - 1
};

struct MapperKill {
  double at_s = 0.0;            // since the start
  int nodes_before = 0;         // the last SLAM_STATUS before the kill
  int nodes_checkpoint = 0;     // the last SLAM_STATUS one checkpoint period before it
  int nodes_after = 0;          // the first SLAM_STATUS of the next run
  long cells_before = 0, cells_after = 0;  // known cells of the last MAP before and the first after
  bool continued() const { return nodes_after >= nodes_checkpoint && nodes_after > 0; }
};

struct Report {
  double duration_s = 0.0;
  std::vector<LoadChannelRow> load;  // exact: every numbered load message looked for in the log
  std::vector<ChannelLoss> channels;
  std::map<std::string, int> restarts;
  std::vector<RssRow> rss;
  std::vector<MapperKill> mapper_kills;
  int kills = 0;
  bool ok() const;
};

// `load_sent`: how many messages the load generator sent per load channel.
Report analyze(const std::string& log_path, const Live& live, const std::map<std::string, int64_t>& load_sent, double warmup_s, Utime end,
               double checkpoint_every_s);
void print(const Report& report);
nlohmann::json toJson(const Report& report);

}  // namespace cairn::soak
