#include "log_index.h"

#include <algorithm>
#include <stdexcept>

#include "bus/lcm_schema.h"
#include "bus/log_file.h"

namespace cairn::dashboard {
namespace {

std::string typeName(const std::vector<uint8_t>& data) {
  if (data.size() < 8) return "";
  uint64_t fingerprint = 0;
  for (size_t i = 0; i < 8; ++i) fingerprint = (fingerprint << 8) | data[i];
  const bus::LcmStruct* type = bus::LcmSchemas::cairn().byFingerprint(static_cast<int64_t>(fingerprint));
  return type ? type->name : "";
}

}  // namespace

LogIndex LogIndex::build(const std::string& path, std::atomic<double>* progress, const std::atomic<bool>* cancel,
                         double checkpoint_period_s, size_t max_channels) {
  bus::LogReader reader(path);
  LogIndex index;
  std::map<std::string, size_t> channel_ids;
  std::vector<int64_t> last_offsets;
  const Utime period = secondsToUtime(checkpoint_period_s);
  while (!cancel->load(std::memory_order_relaxed)) {
    const int64_t offset = reader.offset();
    auto event = reader.next();
    if (!event) break;
    if (index.events == 0) index.start_utime = event->utime;
    if (index.checkpoints.empty() || event->utime >= index.checkpoints.back().utime + period) {
      index.checkpoints.push_back({event->utime, offset, last_offsets});
    }
    index.end_utime = std::max(index.end_utime, event->utime);
    ++index.events;
    auto id = channel_ids.find(event->channel);
    if (id == channel_ids.end()) {
      if (channel_ids.size() >= max_channels) continue;  // played on, but not replayed at a seek
      id = channel_ids.emplace(event->channel, index.channels.size()).first;
      index.channels.push_back(event->channel);
      index.types.push_back(typeName(event->data));
      last_offsets.push_back(-1);
    }
    last_offsets[id->second] = offset;
    if (index.events % 4096 == 0 && reader.fileSize() > 0) {
      progress->store(static_cast<double>(reader.offset()) / static_cast<double>(reader.fileSize()));
    }
  }
  // Later channels are unknown to earlier checkpoints: pad them.
  for (Checkpoint& c : index.checkpoints) c.last_offsets.resize(index.channels.size(), -1);
  index.problems = reader.problems();
  if (index.problems.size() > 20) index.problems.resize(20);
  progress->store(1.0);
  return index;
}

const LogIndex::Checkpoint& LogIndex::checkpointAt(Utime t) const {
  if (checkpoints.empty()) throw std::logic_error("checkpointAt: an empty log has no checkpoints");
  auto it = std::upper_bound(checkpoints.begin(), checkpoints.end(), t,
                             [](Utime value, const Checkpoint& c) { return value < c.utime; });
  return it == checkpoints.begin() ? *it : *(it - 1);
}

}  // namespace cairn::dashboard
