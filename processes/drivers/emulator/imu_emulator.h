#pragma once

// A WitMotion WT901-class IMU on a pty: per simulated sample, one group of
// acceleration, angular-rate and angle frames (yaw integrated from the gyro, roll and
// pitch from gravity). Publishes EMU_IMU with the values as the frames carry them.

#include "drivers/witmotion.h"
#include "emulated_device.h"

namespace cairn::drivers {

class ImuEmulator : public EmulatedDevice {
 public:
  ImuEmulator(const std::string& link_path, FaultOptions faults, bus::Bus& bus)
      : EmulatedDevice("imu", link_path, faults, bus) {}
  void onImu(const sim::ImuSample& imu, Utime now) override;

 protected:
  void onPowerUp() override {
    yaw_rad_ = 0.0;
    last_utime_ = 0;
  }

 private:
  double yaw_rad_ = 0.0;
  Utime last_utime_ = 0;
};

}  // namespace cairn::drivers
