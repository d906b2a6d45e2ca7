#include "lidar_emulator.h"

#include <cmath>

#include "bus/msg_conversion.h"
#include "core/angles.h"

namespace cairn::drivers {

using namespace rplidar;

LidarEmulator::LidarEmulator(const std::string& link_path, LidarEmulatorOptions options, FaultOptions faults,
                             bus::Bus& bus)
    : EmulatedDevice("lidar", link_path, faults, bus), options_(options) {}

void LidarEmulator::onPowerUp() {
  mode_ = Mode::kIdle;
  motor_pwm_ = 0;
  queue_.clear();
  capsule_.clear();
  pending_publish_.clear();
  requests_ = RequestDecoder();
}

double LidarEmulator::deviceAngle(double rep103_rad) const {
  // The inverse of RevolutionAssembler::toRadians.
  double deg = radToDeg(rep103_rad);
  if (!options_.upside_down) deg = -deg;
  deg -= options_.angle_offset_deg;
  deg = std::fmod(deg, 360.0);
  return deg < 0 ? deg + 360.0 : deg;
}

void LidarEmulator::onHostBytes(const std::vector<uint8_t>& bytes, Utime) {
  std::vector<Request> requests;
  requests_.feed(bytes.data(), bytes.size(), &requests);
  for (const auto& r : requests) handle(r);
}

void LidarEmulator::handle(const Request& request) {
  switch (request.command) {
    case kCmdStop:
      mode_ = Mode::kIdle;
      queue_.clear();
      capsule_.clear();
      pending_publish_.clear();
      break;
    case kCmdReset:
      onPowerUp();
      send(std::vector<uint8_t>{'R', 'P', ' ', 'L', 'I', 'D', 'A', 'R', ' ', 'S', 'y', 's', 't', 'e', 'm', '.', '\r', '\n'});
      break;
    case kCmdGetHealth: {
      auto bytes = encodeDescriptor(kHealthSize, false, kTypeHealth);
      const auto body = encodeHealth({0, 0});
      bytes.insert(bytes.end(), body.begin(), body.end());
      send(bytes);
      break;
    }
    case kCmdGetInfo: {
      DeviceInfo info;
      info.model = static_cast<uint8_t>(options_.model);
      info.firmware_major = 1;
      info.firmware_minor = 29;
      info.hardware = 7;
      for (int i = 0; i < 16; ++i) info.serial[i] = static_cast<uint8_t>(0xC0 + i);
      auto bytes = encodeDescriptor(kInfoSize, false, kTypeInfo);
      const auto body = encodeInfo(info);
      bytes.insert(bytes.end(), body.begin(), body.end());
      send(bytes);
      break;
    }
    case kCmdSetMotorPwm:
      if (request.payload.size() == 2) motor_pwm_ = request.payload[0] | (request.payload[1] << 8);
      break;
    case kCmdScan:
    case kCmdExpressScan: {
      const bool express = request.command == kCmdExpressScan;
      mode_ = express ? Mode::kExpress : Mode::kScan;
      first_capsule_ = true;
      queue_.clear();
      capsule_.clear();
      pending_publish_.clear();
      send(express ? encodeDescriptor(kCapsuleSize, true, kTypeExpressScan)
                   : encodeDescriptor(kNodeSize, true, kTypeScan));
      break;
    }
    default: break;  // unknown commands are ignored, as the device does
  }
}

void LidarEmulator::onScan(const LaserScan& scan, Utime now) {
  if (mode_ == Mode::kIdle || motor_pwm_ == 0 || !plugged()) return;
  const double period_s = scan.scan_period_s > 0 ? scan.scan_period_s : 0.1;
  LaserScan sent = scan;
  for (size_t j = 0; j < scan.size(); ++j) {
    Beam beam;
    beam.due = now + secondsToUtime(period_s * static_cast<double>(j) / static_cast<double>(scan.size()));
    beam.angle_deg = deviceAngle(scan.angles_rad[j]);
    const float r = scan.ranges_m[j];
    const bool valid = std::isfinite(r) && r > 0;
    // What the protocol can carry: q2 millimetres (standard) or whole millimetres (express).
    beam.distance_mm = !valid ? 0.0 : mode_ == Mode::kScan ? std::round(r * 4000.0) / 4.0 : std::round(r * 1000.0);
    beam.start = j == 0;
    queue_.push_back(beam);
    const double angle_deg = mode_ == Mode::kScan ? std::round(beam.angle_deg * 64.0) / 64.0 : beam.angle_deg;
    double rep103 = options_.upside_down ? angle_deg + options_.angle_offset_deg : -(angle_deg + options_.angle_offset_deg);
    sent.angles_rad[j] = static_cast<float>(wrapAngle(degToRad(rep103)));
    sent.ranges_m[j] = valid ? static_cast<float>(beam.distance_mm / 1000.0) : INFINITY;
    sent.intensities[j] = mode_ == Mode::kScan && valid ? 47.0f : 0.0f;
  }
  pending_publish_.emplace_back(now, sent);
}

void LidarEmulator::writeBeam(const Beam& beam) {
  if (mode_ == Mode::kScan) {
    Sample s;
    s.angle_deg = beam.angle_deg;
    s.distance_mm = beam.distance_mm;
    s.quality = beam.distance_mm > 0 ? 47 : 0;
    s.start = beam.start;
    send(encodeScanNode(s));
    return;
  }
  capsule_.push_back(beam);
  if (capsule_.size() < kCapsuleSamples) return;
  std::array<uint16_t, 32> distances{};
  for (int k = 0; k < kCapsuleSamples; ++k) distances[k] = static_cast<uint16_t>(capsule_[k].distance_mm);
  send(encodeExpressCapsule(capsule_[0].angle_deg, first_capsule_, distances, {}));
  first_capsule_ = false;
  capsule_.clear();
}

void LidarEmulator::publishSent(const LaserScan& scan, Utime first_beam) {
  LaserScan stamped = scan;
  stamped.utime = first_beam;
  bus_.publish("EMU_LIDAR_SCAN", bus::toMsg(stamped, "laser"));
}

void LidarEmulator::onPoll(Utime now) {
  while (!pending_publish_.empty() && pending_publish_.front().first <= now) {
    publishSent(pending_publish_.front().second, now);
    pending_publish_.pop_front();
  }
  while (!queue_.empty() && queue_.front().due <= now && mode_ != Mode::kIdle) {
    writeBeam(queue_.front());
    queue_.pop_front();
  }
}

}  // namespace cairn::drivers
