#include "emulated_device.h"

#include <spdlog/spdlog.h>

namespace cairn::drivers {

EmulatedDevice::EmulatedDevice(std::string name, std::string link_path, FaultOptions faults, bus::Bus& bus)
    : bus_(bus),
      name_(std::move(name)),
      link_path_(std::move(link_path)),
      faults_(faults),
      rng_(static_cast<uint32_t>(faults.seed) + static_cast<uint32_t>(std::hash<std::string>()(name_))) {}

void EmulatedDevice::plug() {
  pty_.open(link_path_);
  onPowerUp();
  spdlog::info("emulator: {} on {} -> {}", name_, link_path_, pty_.slavePath());
}

void EmulatedDevice::unplug(Utime now, double seconds) {
  if (!pty_.isOpen()) return;
  pty_.close();
  replug_at_ = now + secondsToUtime(seconds);
  spdlog::info("emulator: {} unplugged for {} s", name_, seconds);
}

void EmulatedDevice::poll(Utime now) {
  if (!pty_.isOpen()) {
    if (replug_at_ == 0 || now < replug_at_) {
      onUnpluggedPoll(now);
      return;
    }
    replug_at_ = 0;
    plug();
  }
  std::vector<uint8_t> bytes;
  uint8_t buffer[1024];
  for (size_t n; (n = pty_.readSome(buffer, sizeof buffer)) > 0;) bytes.insert(bytes.end(), buffer, buffer + n);
  if (!bytes.empty()) onHostBytes(bytes, now);
  onPoll(now);
}

bool EmulatedDevice::send(const std::vector<uint8_t>& frame) {
  if (!pty_.isOpen()) return false;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (faults_.garbage_probability > 0 && u(rng_) < faults_.garbage_probability) {
    std::vector<uint8_t> garbage(std::uniform_int_distribution<size_t>(1, 24)(rng_));
    for (auto& b : garbage) b = static_cast<uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng_));
    pty_.write(garbage.data(), garbage.size());
    ++faults_injected_;
  }
  if (faults_.bit_flip_probability > 0 && u(rng_) < faults_.bit_flip_probability && !frame.empty()) {
    std::vector<uint8_t> bad = frame;
    bad[std::uniform_int_distribution<size_t>(0, bad.size() - 1)(rng_)] ^=
        static_cast<uint8_t>(1 << std::uniform_int_distribution<int>(0, 7)(rng_));
    ++faults_injected_;
    return pty_.write(bad.data(), bad.size()) == bad.size();
  }
  return pty_.write(frame.data(), frame.size()) == frame.size();
}

}  // namespace cairn::drivers
