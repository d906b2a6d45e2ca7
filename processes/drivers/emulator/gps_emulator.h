#pragma once

// An NMEA 0183 receiver on a pty: per simulated fix, RMC, VTG and GGA (the order of a
// u-blox receiver's default output), speed and course from consecutive fixes.
// Publishes EMU_GPS with the fix as the GGA sentence carries it.

#include <optional>

#include "drivers/nmea.h"
#include "emulated_device.h"

namespace cairn::drivers {

class GpsEmulator : public EmulatedDevice {
 public:
  GpsEmulator(const std::string& link_path, GpsEmulatorOptions options, FaultOptions faults, bus::Bus& bus)
      : EmulatedDevice("gps", link_path, faults, bus), options_(options) {}
  void onGps(const sim::GpsFix& fix, Utime now) override;

 private:
  GpsEmulatorOptions options_;
  std::optional<sim::GpsFix> last_;
};

}  // namespace cairn::drivers
