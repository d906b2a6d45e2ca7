#include "load_ledger.h"

#include <algorithm>
#include <set>

namespace cairn::soak {

std::vector<LoadChannelRow> LoadLedger::rows() const {
  std::set<std::string> channels;
  for (const auto& [channel, count] : sent_) channels.insert(channel);
  for (const auto& [channel, seqs] : logged_) channels.insert(channel);
  std::vector<LoadChannelRow> out;
  for (const std::string& channel : channels) {
    LoadChannelRow row;
    row.channel = channel;
    const auto s = sent_.find(channel);
    row.sent = s == sent_.end() ? 0 : s->second;
    std::vector<int64_t> seqs;
    const auto l = logged_.find(channel);
    if (l != logged_.end()) seqs = l->second;
    if (row.sent == 0 && seqs.empty()) continue;  // a load channel switched off
    std::sort(seqs.begin(), seqs.end());
    std::vector<int64_t> known;  // distinct numbers that were sent
    for (size_t i = 0; i < seqs.size(); ++i) {
      if (seqs[i] < 0 || seqs[i] >= row.sent) ++row.unknown;
      else if (!known.empty() && known.back() == seqs[i]) ++row.duplicates;
      else known.push_back(seqs[i]);
    }
    row.logged = static_cast<int64_t>(known.size());
    // Nothing logged at all: every message is lost (the logger never recorded this channel).
    row.before_logger = known.empty() ? 0 : known.front();
    int64_t expected = row.before_logger;
    const auto gap = [&row](int64_t first, int64_t last) {
      if (last < first) return;
      row.gaps.push_back({first, last});
      row.lost += last - first + 1;
    };
    for (const int64_t seq : known) {
      gap(expected, seq - 1);
      expected = seq + 1;
    }
    gap(expected, row.sent - 1);
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace cairn::soak
