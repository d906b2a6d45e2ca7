#pragma once

// What every serial driver does the same way: poll the device every few ms, reconnect
// with back-off, report bad frames as dropped messages on its output channel (so they
// show in STATUS_<NAME>), and keep the process state line current:
//   "connected /dev/ttyUSB0, 12 bad frames, 1 reconnects" or "waiting for /dev/ttyUSB0: ...".

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bus/runtime.h"
#include "drivers/device_link.h"

namespace cairn::drivers {

// The options every serial driver has, under `serial:` plus these two.
struct SerialDriverOptions {
  SerialLinkOptions serial;
  double latency_correction_s = 0.0;  // subtracted from the host reception time
  double poll_period_s = 0.002;
  template <class V> void visit(V& v) {
    v("serial", serial);
    v("latency_correction_s", latency_correction_s, options::Range(-1.0, 10.0));
    v("poll_period_s", poll_period_s, options::Range(0.0005, 0.1));
  }
};

class SerialDriver {
 public:
  SerialDriver(bus::Runtime& rt, const SerialDriverOptions& options, std::string output_channel);

  std::function<void(Utime now)> on_connected;
  // Bytes read in one poll, with the host time at which they were read.
  std::function<void(const std::vector<uint8_t>& bytes, Utime received)> on_bytes;
  std::function<void()> on_disconnected;
  // Called every poll while connected (protocol timeouts, keep-alives).
  std::function<void(Utime now)> on_tick;
  // Extra words for the state line ("express scan, 10.0 Hz").
  std::function<std::string()> describe;

  // Registers the poll timer; call once from setup.
  void start();
  // Reports the decoder's running total of bad frames; new ones are counted as dropped.
  void reportBadFrames(int64_t total);
  bool write(const std::vector<uint8_t>& bytes) { return link_.write(bytes); }
  DeviceLink& link() { return link_; }
  Utime stamp(Utime received) const { return received - latency_us_; }

 private:
  void poll();
  bus::Runtime& rt_;
  DeviceLink link_;
  std::string channel_;
  double poll_period_s_;
  Utime latency_us_;
  int64_t bad_frames_reported_ = 0, bad_frames_total_ = 0, bad_frames_base_ = 0;
  std::vector<uint8_t> bytes_;
};

// Wires a session (an object with connected(now), bytes(bytes, received), tick(now),
// badFrames(), describe() and stop()) to a driver: the session sees every poll, its bad
// frames are counted, and it is stopped on shutdown while the device is connected.
template <class Session>
void attachSession(bus::Runtime& rt, const std::shared_ptr<SerialDriver>& driver, const std::shared_ptr<Session>& session) {
  driver->on_connected = [session](Utime now) { session->connected(now); };
  driver->on_bytes = [driver = driver.get(), session](const std::vector<uint8_t>& bytes, Utime received) {
    session->bytes(bytes, received);
    driver->reportBadFrames(session->badFrames());
  };
  driver->on_tick = [session](Utime now) { session->tick(now); };
  driver->describe = [session] { return session->describe(); };
  rt.onShutdown([driver, session] {
    if (driver->link().connected()) session->stop();
  });
}

}  // namespace cairn::drivers
