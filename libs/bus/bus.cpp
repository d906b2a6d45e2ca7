#include "bus/bus.h"

#include <spdlog/spdlog.h>

namespace cairn::bus {
namespace {

// Logs the first few occurrences of a recurring problem, then every 1000th.
bool shouldLog(int64_t count) { return count <= 3 || count % 1000 == 0; }

}  // namespace

void Bus::subscribeRaw(const std::string& channel, RawHandler handler) {
  auto subscription = std::make_unique<Subscription>();
  subscription->pattern = channel;
  subscription->regex = std::regex(channel, std::regex::ECMAScript | std::regex::optimize);
  subscription->handler = std::move(handler);
  subscriptions_.push_back(std::move(subscription));
  onSubscribe(*subscriptions_.back());
}

void Bus::publishRaw(const std::string& channel, const void* data, int size) {
  ++statsFor(channel).published;
  sendBytes(channel, data, size);
}

void Bus::deliver(Subscription& subscription, const std::string& channel, Utime recv_utime, const void* data,
                  int size) {
  ChannelStats& stats = statsFor(channel);
  ++stats.received;
  try {
    subscription.handler(RawMessage{channel, recv_utime, data, size});
  } catch (const std::exception& e) {
    if (shouldLog(++stats.handler_errors)) {
      spdlog::error("handler for {} threw ({} so far): {}", channel, stats.handler_errors, e.what());
    }
  } catch (...) {
    if (shouldLog(++stats.handler_errors)) spdlog::error("handler for {} threw a non-exception", channel);
  }
}

void Bus::deliverToAll(const std::string& channel, Utime recv_utime, const void* data, int size) {
  // Index loop: a handler may subscribe, which grows the vector.
  for (size_t i = 0; i < subscriptions_.size(); ++i) {
    Subscription& subscription = *subscriptions_[i];
    if (subscription.pattern == channel || std::regex_match(channel, subscription.regex)) {
      deliver(subscription, channel, recv_utime, data, size);
    }
  }
}

void Bus::countDropped(const std::string& channel, const std::string& reason) {
  ChannelStats& stats = statsFor(channel);
  if (shouldLog(++stats.dropped)) spdlog::warn("dropped a message on {} ({} so far): {}", channel, stats.dropped, reason);
}

void Bus::countDecodeError(const std::string& channel, int size) {
  ChannelStats& stats = statsFor(channel);
  if (shouldLog(++stats.decode_errors)) {
    spdlog::warn("{} bytes on {} did not decode ({} so far)", size, channel, stats.decode_errors);
  }
}

void Bus::countLatency(const std::string& channel, double latency_s) {
  ChannelStats& stats = statsFor(channel);
  stats.latency_sum_s += latency_s;
  stats.latency_max_s = stats.latency_count == 0 ? latency_s : std::max(stats.latency_max_s, latency_s);
  ++stats.latency_count;
}

ChannelStats& Bus::statsFor(const std::string& channel) {
  auto [it, inserted] = stats_.try_emplace(channel);
  if (inserted) it->second.channel = channel;
  return it->second;
}

std::vector<ChannelStats> Bus::stats() const {
  std::vector<ChannelStats> all;
  all.reserve(stats_.size());
  for (const auto& [name, stats] : stats_) all.push_back(stats);
  return all;
}

const ChannelStats* Bus::stats(const std::string& channel) const {
  const auto it = stats_.find(channel);
  return it == stats_.end() ? nullptr : &it->second;
}

}  // namespace cairn::bus
