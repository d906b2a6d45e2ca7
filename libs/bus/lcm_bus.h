#pragma once

#include <vector>
#include <memory>
#include <string>

#include "bus/bus.h"

namespace lcm {
class LCM;
class Subscription;
}

namespace cairn::bus {

// The live bus: LCM over UDP multicast (or any LCM provider URL).
class LcmBus : public Bus {
 public:
  // An empty url uses $LCM_DEFAULT_URL, else kDefaultUrl. Throws if LCM cannot start.
  explicit LcmBus(const std::string& url = "");
  ~LcmBus() override;

  static constexpr const char* kDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

  Utime now() const override { return wallUtime(); }
  int handle(int timeout_ms) override;
  const std::string& url() const { return url_; }
  void setReceiveQueue(int messages) override;

 protected:
  void sendBytes(const std::string& channel, const void* data, int size) override;
  void onSubscribe(const std::string& pattern) override;

 private:
  void listen();
  int queueCapacity() const;

  std::string url_;
  std::unique_ptr<lcm::LCM> lcm_;
  // One wire subscription for the union of the patterns, so that LCM hands over each
  // message once and the bus checks and counts it once, however many subscriptions match.
  std::vector<std::string> patterns_;
  lcm::Subscription* wire_ = nullptr;
  bool wire_dirty_ = false;
  bool dispatching_ = false;
  int receive_queue_ = 0;
};

}  // namespace cairn::bus
