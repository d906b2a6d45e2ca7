#pragma once

// A serial device that may come and go: opens it, reads what arrives, and after an
// unplug (read error) or silence (no byte for no_data_timeout_s) closes it and retries
// with exponential back-off. The protocol on top is told through the returned events.

#include <cstdint>
#include <string>
#include <vector>

#include "core/options.h"
#include "core/time.h"
#include "drivers/serial_port.h"

namespace cairn::drivers {

struct SerialLinkOptions {
  std::string device = "/dev/ttyUSB0";
  int baud_rate = 115200;
  double reconnect_initial_s = 0.1;  // first retry after a failure; doubles up to the max
  double reconnect_max_s = 2.0;
  double no_data_timeout_s = 2.0;    // silence this long counts as a disconnect
  template <class V> void visit(V& v) {
    v("device", device);
    v("baud_rate", baud_rate, options::Range(1200, 4000000));
    v("reconnect_initial_s", reconnect_initial_s, options::Range(0.001, 60.0));
    v("reconnect_max_s", reconnect_max_s, options::Range(0.001, 600.0));
    v("no_data_timeout_s", no_data_timeout_s, options::Range(0.01, 600.0));
  }
  bool isValid(std::string* error) const {
    if (!isStandardBaudRate(baud_rate)) *error = "baud_rate " + std::to_string(baud_rate) + " is not a standard rate";
    else if (reconnect_max_s < reconnect_initial_s) *error = "reconnect_max_s must be at least reconnect_initial_s";
    else return true;
    return false;
  }
};

// Exponential back-off between reconnection attempts.
class Backoff {
 public:
  Backoff(double initial_s, double max_s) : initial_s_(initial_s), max_s_(max_s), next_s_(initial_s) {}
  // The delay before the next attempt; each call doubles the following one.
  double next() {
    const double d = next_s_;
    next_s_ = next_s_ * 2.0 > max_s_ ? max_s_ : next_s_ * 2.0;
    return d;
  }
  void reset() { next_s_ = initial_s_; }

 private:
  double initial_s_, max_s_, next_s_;
};

class DeviceLink {
 public:
  enum class Event { kNone, kConnected, kDisconnected };

  explicit DeviceLink(SerialLinkOptions options);

  // Called often (every few ms): tries to (re)connect when due, reads available bytes
  // into *bytes (cleared first) and returns what happened to the connection.
  Event poll(Utime now, std::vector<uint8_t>* bytes);
  bool write(const std::vector<uint8_t>& bytes);
  // The protocol decided the device is not answering: close and retry later.
  void drop(Utime now, const std::string& reason);

  bool connected() const { return port_.isOpen(); }
  SerialPort& port() { return port_; }
  const SerialLinkOptions& options() const { return options_; }
  int64_t connects() const { return connects_; }
  int64_t disconnects() const { return disconnects_; }
  const std::string& lastError() const { return last_error_; }
  // One line for the process state: "connected /dev/x" or "waiting for /dev/x: reason".
  std::string describe() const;

 private:
  SerialLinkOptions options_;
  SerialPort port_;
  Backoff backoff_;
  Utime next_attempt_ = 0;
  Utime last_byte_ = 0;
  int64_t connects_ = 0, disconnects_ = 0;
  std::string last_error_;
};

}  // namespace cairn::drivers
