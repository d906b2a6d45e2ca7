#pragma once

// The message bus every process talks through. Typed publish/subscribe over LCM-encoded
// messages; implementations are LcmBus (live, UDP multicast), MemoryBus (tests) and
// OfflineBus (log replay). A bus is single-threaded: handlers run inside the call that
// pumps it.
//
// Bad input never escapes. Before any typed handler decodes a message, the bus checks it
// once (input_guard.h): malformed bytes (array counts beyond the message, bad strings)
// count as decode errors, non-finite values and far-future stamps are rejected and
// counted; none of them reach a typed handler. Raw subscriptions see every message. A
// handler that throws is logged and counted, and a handler can reject a decoded message
// with countDropped(). Counters are per message and channel, however many subscriptions
// it reaches.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "core/time.h"

namespace cairn::bus {

struct RawMessage {
  const std::string& channel;
  Utime recv_utime;
  const void* data;
  int size;
};

struct ChannelStats {
  std::string channel;
  int64_t received = 0;
  int64_t published = 0;
  int64_t decode_errors = 0;
  int64_t handler_errors = 0;
  int64_t dropped = 0;
  int64_t rejected_non_finite = 0;
  int64_t rejected_stamp = 0;
  int64_t clock_jumps = 0;
  std::string last_problem;  // the last rejection or drop, in words
  double latency_sum_s = 0.0;
  double latency_max_s = 0.0;
  int64_t latency_count = 0;
  double latencyMean() const { return latency_count ? latency_sum_s / static_cast<double>(latency_count) : 0.0; }
};

class Bus {
 public:
  using RawHandler = std::function<void(const RawMessage&)>;

  virtual ~Bus();
  Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  // Time of the bus: wall clock when live, the current log event's time when offline.
  virtual Utime now() const = 0;

  // Waits up to timeout_ms for messages and runs their handlers; returns how many ran.
  virtual int handle(int timeout_ms) = 0;

  template <class Msg> void publish(const std::string& channel, const Msg& msg) {
    const int size = msg.getEncodedSize();
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    msg.encode(bytes.data(), 0, size);
    publishRaw(channel, bytes.data(), size);
  }

  // `channel` is an LCM channel pattern (a regular expression matched in full).
  template <class Msg> void subscribe(const std::string& channel, std::function<void(const Msg&)> handler) {
    addSubscription(channel, true, [this, handler = std::move(handler)](const RawMessage& raw) {
      Msg msg;
      if (msg.decode(raw.data, 0, raw.size) != raw.size) {
        countDecodeError(raw.channel, raw.size, "not a " + std::string(Msg::getTypeName()));
        return;
      }
      handler(msg);
    });
  }

  // Every message on matching channels, unchecked.
  void subscribeRaw(const std::string& channel, RawHandler handler) { addSubscription(channel, false, std::move(handler)); }
  void publishRaw(const std::string& channel, const void* data, int size);

  // For handlers that reject a decoded message (NaN, stale, out of order).
  void countDropped(const std::string& channel, const std::string& reason);

  // How many received messages may wait for handle() before more are dropped (live only:
  // LCM's receive thread drops beyond it, unseen). 0 keeps the default, 30 per pattern,
  // enough for a process that may skip a stale message; a logger must not.
  virtual void setReceiveQueue(int messages) { (void)messages; }
  std::vector<ChannelStats> stats() const;
  const ChannelStats* stats(const std::string& channel) const;

 protected:
  virtual void sendBytes(const std::string& channel, const void* data, int size) = 0;
  // Called after each subscription is stored; LcmBus listens on the wire for the patterns.
  virtual void onSubscribe(const std::string& pattern) { (void)pattern; }

  // Checks one message once and runs every matching subscription, in the order they were made.
  void deliverToAll(const std::string& channel, Utime recv_utime, const void* data, int size);

 private:
  struct Subscription {
    std::string pattern;
    std::regex regex;
    bool typed;  // decodes: sees only messages that pass the input guard
    RawHandler handler;
  };
  struct Channel;

  void addSubscription(const std::string& channel, bool typed, RawHandler handler);
  // Appends the subscriptions from index *matched on that match `channel`.
  void matchNew(const std::string& channel, size_t* matched, std::vector<Subscription*>* matches) const;
  Channel& channelFor(const std::string& channel);
  ChannelStats& statsFor(const std::string& channel);
  void countDecodeError(const std::string& channel, int size, const std::string& why);
  void run(Subscription& subscription, ChannelStats& stats, const RawMessage& raw);

  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  std::map<std::string, std::unique_ptr<Channel>> channels_;
};

}  // namespace cairn::bus
