#pragma once

#include <deque>

#include "bus/bus.h"

namespace cairn::bus {

// An in-process bus: published messages are queued and delivered, in order, by
// handle(). Its clock is set by the caller, so tests and log replay are deterministic.
class MemoryBus : public Bus {
 public:
  Utime now() const override { return now_; }
  void setNow(Utime utime) { now_ = utime; }

  // Delivers queued messages (including ones published by handlers meanwhile) until
  // the queue is empty; timeout_ms is ignored.
  int handle(int timeout_ms) override;
  int handleAll() { return handle(0); }

  // Injects a message as if it came from another process.
  void inject(const std::string& channel, Utime recv_utime, const void* data, int size);
  size_t queued() const { return queue_.size(); }

 protected:
  void sendBytes(const std::string& channel, const void* data, int size) override;

 private:
  struct Queued {
    std::string channel;
    Utime utime;
    std::vector<uint8_t> bytes;
  };
  std::deque<Queued> queue_;
  Utime now_ = 0;
};

}  // namespace cairn::bus
