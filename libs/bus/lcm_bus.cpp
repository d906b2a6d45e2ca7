#include "bus/lcm_bus.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

namespace cairn::bus {

LcmBus::LcmBus(const std::string& url) {
  url_ = url;
  if (url_.empty()) {
    const char* env = std::getenv("LCM_DEFAULT_URL");
    url_ = env && *env ? env : kDefaultUrl;
  }
  lcm_ = std::make_unique<lcm::LCM>(url_);
  if (!lcm_->good()) {
    throw std::runtime_error("cannot start LCM on " + url_ +
                             " (for multicast on one machine: ip route add 224.0.0.0/4 dev lo)");
  }
}

LcmBus::~LcmBus() = default;

int LcmBus::handle(int timeout_ms) {
  if (wire_dirty_) listen();
  dispatching_ = true;
  const int status = lcm_->handleTimeout(timeout_ms);
  dispatching_ = false;
  return status > 0 ? 1 : 0;
}

void LcmBus::sendBytes(const std::string& channel, const void* data, int size) {
  lcm_->publish(channel, data, static_cast<unsigned int>(size));
}

void LcmBus::onSubscribe(const std::string& pattern) {
  if (std::find(patterns_.begin(), patterns_.end(), pattern) != patterns_.end()) return;
  patterns_.push_back(pattern);
  // Not from inside LCM's dispatch (a handler that subscribes): the next handle() listens.
  wire_dirty_ = true;
  if (!dispatching_) listen();
}

void LcmBus::listen() {
  wire_dirty_ = false;
  std::string all;
  for (const std::string& p : patterns_) all += (all.empty() ? "(" : "|(") + p + ")";
  if (wire_) lcm_->unsubscribe(wire_);
  wire_ = lcm_->subscribeFunction(
      all,
      +[](const lcm::ReceiveBuffer* buffer, const std::string& channel, LcmBus* bus) {
        bus->deliverToAll(channel, buffer->recv_utime, buffer->data, static_cast<int>(buffer->data_size));
      },
      this);
  // LCM's default of 30 queued messages was per pattern; one subscription now serves all.
  wire_->setQueueCapacity(queueCapacity());
}

int LcmBus::queueCapacity() const {
  return receive_queue_ > 0 ? receive_queue_ : static_cast<int>(30 * patterns_.size());
}

void LcmBus::setReceiveQueue(int messages) {
  receive_queue_ = messages;
  if (wire_) wire_->setQueueCapacity(queueCapacity());
}

}  // namespace cairn::bus
