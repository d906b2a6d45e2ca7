#include "bus/memory_bus.h"

namespace cairn::bus {

int MemoryBus::handle(int /*timeout_ms*/) {
  int count = 0;
  while (!queue_.empty()) {
    Queued message = std::move(queue_.front());
    queue_.pop_front();
    deliverToAll(message.channel, message.utime, message.bytes.data(), static_cast<int>(message.bytes.size()));
    ++count;
  }
  return count;
}

void MemoryBus::inject(const std::string& channel, Utime recv_utime, const void* data, int size) {
  const auto* begin = static_cast<const uint8_t*>(data);
  queue_.push_back({channel, recv_utime, std::vector<uint8_t>(begin, begin + size)});
}

void MemoryBus::sendBytes(const std::string& channel, const void* data, int size) { inject(channel, now_, data, size); }

}  // namespace cairn::bus
