#include "plot_sampler.h"

#include "bus/lcm_walker.h"
#include "frame_writer.h"
#include "message_paths.h"

namespace cairn::dashboard {

bool PlotSampler::add(uint64_t session, const SeriesKey& key, const std::string& type_name, std::string* error) {
  const bus::LcmStruct* type = type_name.empty() ? nullptr : bus::LcmSchemas::cairn().byName(type_name);
  if (!type) {
    *error = "no message of a cairn type on " + key.channel + " yet";
    return false;
  }
  if (!isNumericPath(*type, key.path, error)) return false;
  auto& series = sessions_[session];
  if (series.count(key)) return true;
  if (series.size() >= max_series_) {
    *error = "at most " + std::to_string(max_series_) + " series per page";
    return false;
  }
  series[key];
  ++channels_[key.channel];
  return true;
}

void PlotSampler::remove(uint64_t session, const SeriesKey& key) {
  auto s = sessions_.find(session);
  if (s == sessions_.end() || s->second.erase(key) == 0) return;
  if (--channels_[key.channel] == 0) channels_.erase(key.channel);
}

std::vector<SeriesKey> PlotSampler::removeSession(uint64_t session) {
  std::vector<SeriesKey> keys;
  const auto s = sessions_.find(session);
  if (s == sessions_.end()) return keys;
  for (const auto& [key, series] : s->second) keys.push_back(key);
  for (const SeriesKey& key : keys) remove(session, key);
  sessions_.erase(session);
  return keys;
}

void PlotSampler::onMessage(const std::string& channel, Utime recv_utime, const void* data, int size) {
  if (!wants(channel)) return;
  // Which sessions plot which paths of this channel.
  std::map<std::string, std::vector<Series*>> wanted;
  for (auto& [session, series] : sessions_) {
    for (auto& [key, s] : series) {
      if (key.channel == channel) wanted[key.path].push_back(&s);
    }
  }
  std::vector<std::pair<std::vector<Series*>*, double>> values;
  NumericLeaves leaves([&](const std::string& path, double value) {
    const auto w = wanted.find(path);
    if (w != wanted.end()) values.emplace_back(&w->second, value);
  });
  const bus::LcmWalk walk = bus::walkLcm(bus::LcmSchemas::cairn(), data, static_cast<size_t>(size), &leaves);
  if (walk.malformed) return;
  Utime stamp = recv_utime;
  if (walk.type->has_utime) bus::readUtime(data, static_cast<size_t>(size), &stamp);
  for (const auto& [targets, value] : values) {
    for (Series* s : *targets) {
      if (s->ts.size() >= max_pending_) {
        // A page that is not flushed keeps the newest samples.
        s->ts.erase(s->ts.begin());
        s->vs.erase(s->vs.begin());
        ++s->dropped;
      }
      s->ts.push_back(utimeToSeconds(stamp));
      s->vs.push_back(value);
    }
  }
}

std::vector<std::pair<uint64_t, std::string>> PlotSampler::takeFrames() {
  std::vector<std::pair<uint64_t, std::string>> frames;
  for (auto& [session, series] : sessions_) {
    uint32_t with_samples = 0;
    for (const auto& [key, s] : series) with_samples += s.ts.empty() ? 0 : 1;
    if (with_samples == 0) continue;
    FrameWriter frame("plot", 1);
    auto& packer = frame.key("series");
    packer.pack_array(with_samples);
    for (auto& [key, s] : series) {
      if (s.ts.empty()) continue;
      packer.pack_map(4);
      put(packer, "channel", key.channel);
      put(packer, "path", key.path);
      const auto pack = [&packer](const char* name, const std::vector<double>& v) {
        packer.pack(std::string(name));
        packer.pack_bin(static_cast<uint32_t>(v.size() * sizeof(double)));
        packer.pack_bin_body(reinterpret_cast<const char*>(v.data()), static_cast<uint32_t>(v.size() * sizeof(double)));
      };
      pack("ts", s.ts);
      pack("vs", s.vs);
      s.ts.clear();
      s.vs.clear();
    }
    frames.emplace_back(session, frame.str());
  }
  return frames;
}

}  // namespace cairn::dashboard
