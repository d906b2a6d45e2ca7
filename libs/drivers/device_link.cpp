#include "drivers/device_link.h"

namespace cairn::drivers {

DeviceLink::DeviceLink(SerialLinkOptions options)
    : options_(std::move(options)), backoff_(options_.reconnect_initial_s, options_.reconnect_max_s) {}

DeviceLink::Event DeviceLink::poll(Utime now, std::vector<uint8_t>* bytes) {
  bytes->clear();
  if (!port_.isOpen()) {
    if (now < next_attempt_) return Event::kNone;
    std::string error;
    if (!port_.open(options_.device, options_.baud_rate, &error)) {
      last_error_ = error;
      next_attempt_ = now + secondsToUtime(backoff_.next());
      return Event::kNone;
    }
    ++connects_;
    last_byte_ = now;
    last_error_.clear();
    return Event::kConnected;
  }
  uint8_t buffer[4096];
  for (int chunk = 0; chunk < 16; ++chunk) {
    const long n = port_.readSome(buffer, sizeof buffer);
    if (n == SerialPort::kDisconnected) {
      drop(now, "device gone");
      return Event::kDisconnected;
    }
    if (n == 0) break;
    bytes->insert(bytes->end(), buffer, buffer + n);
  }
  if (!bytes->empty()) {
    last_byte_ = now;
    backoff_.reset();  // a device that talks is healthy again
  } else if (now - last_byte_ > secondsToUtime(options_.no_data_timeout_s)) {
    drop(now, "no data for " + std::to_string(options_.no_data_timeout_s) + " s");
    return Event::kDisconnected;
  }
  return Event::kNone;
}

bool DeviceLink::write(const std::vector<uint8_t>& bytes) {
  return port_.isOpen() && port_.writeAll(bytes.data(), bytes.size());
}

void DeviceLink::drop(Utime now, const std::string& reason) {
  if (!port_.isOpen()) return;
  port_.close();
  ++disconnects_;
  last_error_ = reason;
  next_attempt_ = now + secondsToUtime(backoff_.next());
}

std::string DeviceLink::describe() const {
  if (port_.isOpen()) return "connected " + options_.device;
  return "waiting for " + options_.device + (last_error_.empty() ? "" : ": " + last_error_);
}

}  // namespace cairn::drivers
