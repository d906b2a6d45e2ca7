#include "serial_driver.h"

#include <spdlog/spdlog.h>

namespace cairn::drivers {

SerialDriver::SerialDriver(bus::Runtime& rt, const SerialDriverOptions& options, std::string output_channel)
    : rt_(rt),
      link_(options.serial),
      channel_(std::move(output_channel)),
      poll_period_s_(options.poll_period_s),
      latency_us_(secondsToUtime(options.latency_correction_s)) {}

void SerialDriver::start() {
  rt_.every(poll_period_s_, [this] { poll(); });
  rt_.every(0.25, [this] {
    std::string state = link_.describe() + ", " + std::to_string(bad_frames_reported_) + " bad frames, " +
                        std::to_string(link_.disconnects()) + " reconnects";
    if (describe && link_.connected()) state += ", " + describe();
    rt_.setState(state);
  });
}

void SerialDriver::reportBadFrames(int64_t total) {
  // Decoders restart from zero after a reconnect; keep a running total across them.
  const int64_t all = bad_frames_base_ + total;
  while (bad_frames_reported_ < all) {
    rt_.bus().countDropped(channel_, "bad frame from " + link_.options().device);
    ++bad_frames_reported_;
  }
  bad_frames_total_ = total;
}

void SerialDriver::poll() {
  const Utime now = rt_.now();
  const auto event = link_.poll(now, &bytes_);
  if (event == DeviceLink::Event::kConnected) {
    bad_frames_base_ += bad_frames_total_;
    bad_frames_total_ = 0;
    spdlog::info("{}: connected to {}", rt_.name(), link_.options().device);
    if (on_connected) on_connected(now);
  } else if (event == DeviceLink::Event::kDisconnected) {
    spdlog::warn("{}: lost {} ({}); retrying with back-off", rt_.name(), link_.options().device, link_.lastError());
    if (on_disconnected) on_disconnected();
    return;
  }
  if (!link_.connected()) return;
  if (!bytes_.empty() && on_bytes) on_bytes(bytes_, now);
  if (on_tick && link_.connected()) on_tick(now);
}

}  // namespace cairn::drivers
