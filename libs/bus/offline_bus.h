#pragma once

#include "bus/log_file.h"
#include "bus/memory_bus.h"

namespace cairn::bus {

// The bus of offline mode: a MemoryBus whose clock is the log's, and whose published
// messages are also written to an output log. Like LCM, a process also receives what
// it publishes on channels it subscribes to.
class OfflineBus : public MemoryBus {
 public:
  explicit OfflineBus(LogWriter* output) : output_(output) {}

 protected:
  void sendBytes(const std::string& channel, const void* data, int size) override {
    if (output_) output_->write(now(), channel, data, static_cast<size_t>(size));
    MemoryBus::sendBytes(channel, data, size);
  }

 private:
  LogWriter* output_;
};

}  // namespace cairn::bus
