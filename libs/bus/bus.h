#pragma once

// The message bus every process talks through. Typed publish/subscribe over LCM-encoded
// messages; implementations are LcmBus (live, UDP multicast), MemoryBus (tests) and
// OfflineBus (log replay). A bus is single-threaded: handlers run inside the call that
// pumps it.
//
// Bad input never escapes: bytes that do not decode as the subscribed type are counted
// as decode errors, a handler that throws is logged and counted, and a handler can
// reject a decoded message with countDropped().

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
  double latency_sum_s = 0.0;
  double latency_max_s = 0.0;
  int64_t latency_count = 0;
  double latencyMean() const { return latency_count ? latency_sum_s / static_cast<double>(latency_count) : 0.0; }
};

class Bus {
 public:
  using RawHandler = std::function<void(const RawMessage&)>;

  virtual ~Bus() = default;
  Bus() = default;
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
    subscribeRaw(channel, [this, handler = std::move(handler)](const RawMessage& raw) {
      Msg msg;
      if (msg.decode(raw.data, 0, raw.size) != raw.size) {
        countDecodeError(raw.channel, raw.size);
        return;
      }
      countLatency(raw.channel, utimeToSeconds(raw.recv_utime - msg.utime));
      handler(msg);
    });
  }

  void subscribeRaw(const std::string& channel, RawHandler handler);
  void publishRaw(const std::string& channel, const void* data, int size);

  // For handlers that reject a decoded message (NaN, stale, out of order).
  void countDropped(const std::string& channel, const std::string& reason);

  std::vector<ChannelStats> stats() const;
  const ChannelStats* stats(const std::string& channel) const;

 protected:
  struct Subscription {
    std::string pattern;
    std::regex regex;
    RawHandler handler;
  };

  virtual void sendBytes(const std::string& channel, const void* data, int size) = 0;
  // Called once per subscription, after it is stored; LcmBus subscribes on the wire.
  virtual void onSubscribe(Subscription& subscription) { (void)subscription; }

  // Runs one subscription's handler on one message, counting what happens.
  void deliver(Subscription& subscription, const std::string& channel, Utime recv_utime, const void* data, int size);
  // Runs every matching subscription, in the order they were made.
  void deliverToAll(const std::string& channel, Utime recv_utime, const void* data, int size);

 private:
  ChannelStats& statsFor(const std::string& channel);
  void countDecodeError(const std::string& channel, int size);
  void countLatency(const std::string& channel, double latency_s);

  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  std::map<std::string, ChannelStats> stats_;
};

}  // namespace cairn::bus
