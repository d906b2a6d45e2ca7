#pragma once

#include <list>
#include <memory>
#include <string>

#include "bus/bus.h"

namespace lcm {
class LCM;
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

 protected:
  void sendBytes(const std::string& channel, const void* data, int size) override;
  void onSubscribe(Subscription& subscription) override;

 private:
  struct Context {
    LcmBus* bus;
    Subscription* subscription;
  };
  std::string url_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::list<Context> contexts_;  // stable addresses for LCM's callbacks
};

}  // namespace cairn::bus
