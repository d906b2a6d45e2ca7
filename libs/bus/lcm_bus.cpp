#include "bus/lcm_bus.h"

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
  const int status = lcm_->handleTimeout(timeout_ms);
  return status > 0 ? 1 : 0;
}

void LcmBus::sendBytes(const std::string& channel, const void* data, int size) {
  lcm_->publish(channel, data, static_cast<unsigned int>(size));
}

void LcmBus::onSubscribe(Subscription& subscription) {
  contexts_.push_back({this, &subscription});
  lcm_->subscribeFunction(
      subscription.pattern,
      +[](const lcm::ReceiveBuffer* buffer, const std::string& channel, Context* context) {
        context->bus->deliver(*context->subscription, channel, buffer->recv_utime, buffer->data,
                              static_cast<int>(buffer->data_size));
      },
      &contexts_.back());
}

}  // namespace cairn::bus
