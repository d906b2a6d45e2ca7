#include "bus/bus.h"

#include <spdlog/spdlog.h>

#include "bus/input_guard.h"

namespace cairn::bus {
namespace {

// Logs the first few occurrences of a recurring problem, then every 1000th.
bool shouldLog(int64_t count) { return count <= 3 || count % 1000 == 0; }

// Channels counted one by one; traffic on further channel names (only a pattern such as
// ".*" reaches them) shares one entry, so that no stream of new names grows the table.
constexpr size_t kMaxChannels = 512;
const char* kOtherChannels = "(other channels)";

}  // namespace

struct Bus::Channel {
  ChannelStats stats;
  StampGuard stamps;
  size_t matched_subscriptions = 0;     // how many of subscriptions_ `matches` was computed over
  std::vector<Subscription*> matches;   // the subscriptions this channel reaches, in order
};

Bus::Bus() = default;
Bus::~Bus() = default;

void Bus::addSubscription(const std::string& channel, bool typed, RawHandler handler) {
  auto subscription = std::make_unique<Subscription>();
  subscription->pattern = channel;
  subscription->regex = std::regex(channel, std::regex::ECMAScript | std::regex::optimize);
  subscription->typed = typed;
  subscription->handler = std::move(handler);
  subscriptions_.push_back(std::move(subscription));
  onSubscribe(channel);
}

void Bus::publishRaw(const std::string& channel, const void* data, int size) {
  ++statsFor(channel).published;
  sendBytes(channel, data, size);
}

void Bus::run(Subscription& subscription, ChannelStats& stats, const RawMessage& raw) {
  try {
    subscription.handler(raw);
  } catch (const std::exception& e) {
    if (shouldLog(++stats.handler_errors)) {
      spdlog::error("handler for {} threw ({} so far): {}", raw.channel, stats.handler_errors, e.what());
    }
  } catch (...) {
    if (shouldLog(++stats.handler_errors)) spdlog::error("handler for {} threw a non-exception", raw.channel);
  }
}

void Bus::matchNew(const std::string& channel, size_t* matched, std::vector<Subscription*>* matches) const {
  for (; *matched < subscriptions_.size(); ++*matched) {
    Subscription& s = *subscriptions_[*matched];
    if (s.pattern == channel || std::regex_match(channel, s.regex)) matches->push_back(&s);
  }
}

void Bus::deliverToAll(const std::string& channel, Utime recv_utime, const void* data, int size) {
  auto it = channels_.find(channel);
  std::vector<Subscription*> uncached;
  if (it == channels_.end()) {
    size_t matched = 0;
    matchNew(channel, &matched, &uncached);
    if (uncached.empty()) return;  // nothing here listens: neither counted nor kept
    if (channels_.size() < kMaxChannels) {
      Channel& ch = channelFor(channel);
      ch.matches = std::move(uncached);
      ch.matched_subscriptions = matched;
      it = channels_.find(channel);
    }
  }
  Channel& ch = it != channels_.end() ? *it->second : channelFor(kOtherChannels);
  std::vector<Subscription*>& matches = it != channels_.end() ? ch.matches : uncached;
  // Subscriptions made since the last message on this channel (handlers may subscribe).
  if (it != channels_.end()) matchNew(channel, &ch.matched_subscriptions, &ch.matches);
  if (matches.empty()) return;
  ChannelStats& stats = ch.stats;
  ++stats.received;
  const RawMessage raw{channel, recv_utime, data, size};
  bool checked = false, passed = false;
  // Index loop: a handler may subscribe, which grows the vector.
  for (size_t i = 0; i < matches.size(); ++i) {
    Subscription& subscription = *matches[i];
    if (subscription.typed && !checked) {
      checked = true;
      const InputCheck check = checkInput(data, static_cast<size_t>(std::max(size, 0)), now(), &ch.stamps);
      passed = check.delivers();
      switch (check.verdict) {
        case InputVerdict::kOk:
          break;
        case InputVerdict::kMalformed:
          countDecodeError(channel, size, check.problem);
          break;
        case InputVerdict::kNonFinite:
          stats.last_problem = check.problem;
          if (shouldLog(++stats.rejected_non_finite)) {
            spdlog::warn("rejected a message on {} ({} so far): {}", channel, stats.rejected_non_finite, check.problem);
          }
          break;
        case InputVerdict::kStampAhead:
          stats.last_problem = check.problem;
          if (shouldLog(++stats.rejected_stamp)) {
            spdlog::warn("rejected a message on {} ({} so far): {}", channel, stats.rejected_stamp, check.problem);
          }
          break;
        case InputVerdict::kClockJump:
          stats.last_problem = check.problem;
          ++stats.clock_jumps;
          spdlog::warn("{}: {}", channel, check.problem);
          break;
      }
      if (passed && check.has_utime) {
        // In double: a decoded stamp may be anything, and the difference of two int64 overflow.
        const double latency_s = utimeToSeconds(recv_utime) - utimeToSeconds(check.utime);
        stats.latency_sum_s += latency_s;
        stats.latency_max_s = stats.latency_count == 0 ? latency_s : std::max(stats.latency_max_s, latency_s);
        ++stats.latency_count;
      }
    }
    if (subscription.typed && !passed) continue;
    run(subscription, stats, raw);
  }
}

void Bus::countDropped(const std::string& channel, const std::string& reason) {
  ChannelStats& stats = statsFor(channel);
  stats.last_problem = reason;
  if (shouldLog(++stats.dropped)) spdlog::warn("dropped a message on {} ({} so far): {}", channel, stats.dropped, reason);
}

void Bus::countDecodeError(const std::string& channel, int size, const std::string& why) {
  ChannelStats& stats = statsFor(channel);
  stats.last_problem = why;
  if (shouldLog(++stats.decode_errors)) {
    spdlog::warn("{} bytes on {} did not decode ({} so far): {}", size, channel, stats.decode_errors, why);
  }
}

Bus::Channel& Bus::channelFor(const std::string& channel) {
  auto& slot = channels_[channel];
  if (!slot) {
    slot = std::make_unique<Channel>();
    slot->stats.channel = channel;
  }
  return *slot;
}

ChannelStats& Bus::statsFor(const std::string& channel) { return channelFor(channel).stats; }

std::vector<ChannelStats> Bus::stats() const {
  std::vector<ChannelStats> all;
  all.reserve(channels_.size());
  for (const auto& [name, channel] : channels_) {
    const ChannelStats& s = channel->stats;
    if (s.received || s.published || s.decode_errors || s.dropped) all.push_back(s);
  }
  return all;
}

const ChannelStats* Bus::stats(const std::string& channel) const {
  const auto it = channels_.find(channel);
  return it == channels_.end() ? nullptr : &it->second->stats;
}

}  // namespace cairn::bus
