#pragma once

// An RPLIDAR A2 on a pty: answers GET_INFO / GET_HEALTH, spins when the host sets a
// motor duty, and streams the simulator's sweeps as standard nodes or express capsules,
// each beam written at its capture time (one revolution after the simulator produced
// it, since a sweep is known only when it ends). Publishes EMU_LIDAR_SCAN per sweep:
// the ranges and angles as the protocol carries them, stamped when its first beam went out.

#include <array>
#include <deque>

#include "drivers/rplidar_protocol.h"
#include "emulated_device.h"

namespace cairn::drivers {

class LidarEmulator : public EmulatedDevice {
 public:
  LidarEmulator(const std::string& link_path, LidarEmulatorOptions options, FaultOptions faults, bus::Bus& bus);
  void onScan(const LaserScan& scan, Utime now) override;

 protected:
  void onHostBytes(const std::vector<uint8_t>& bytes, Utime now) override;
  void onPoll(Utime now) override;
  void onPowerUp() override;

 private:
  enum class Mode { kIdle, kScan, kExpress };
  struct Beam {
    Utime due;
    double angle_deg;
    double distance_mm;
    bool start;
  };
  void handle(const rplidar::Request& request);
  void writeBeam(const Beam& beam);
  void publishSent(const LaserScan& scan, Utime first_beam);
  double deviceAngle(double rep103_rad) const;

  LidarEmulatorOptions options_;
  rplidar::RequestDecoder requests_;
  Mode mode_ = Mode::kIdle;
  int motor_pwm_ = 0;
  bool first_capsule_ = true;
  std::deque<Beam> queue_;
  std::vector<Beam> capsule_;
  std::deque<std::pair<Utime, LaserScan>> pending_publish_;
};

}  // namespace cairn::drivers
