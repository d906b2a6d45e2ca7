#pragma once

// One emulated serial device on a pseudo-terminal: what the host sends is read every
// poll, what the device sends goes through the fault injector, and SIGUSR1 "unplugs"
// it (closes the pty) for a while. Subclasses speak the protocol; each also publishes
// what it sent on EMU_<CHANNEL>, so tests can compare the driver's output with it.

#include <random>
#include <string>
#include <vector>

#include "bus/bus.h"
#include "drivers/pseudo_terminal.h"
#include "emulator_options.h"
#include "sim/sensor_data.h"

namespace cairn::drivers {

class EmulatedDevice {
 public:
  EmulatedDevice(std::string name, std::string link_path, FaultOptions faults, bus::Bus& bus);
  virtual ~EmulatedDevice() = default;
  EmulatedDevice(const EmulatedDevice&) = delete;
  EmulatedDevice& operator=(const EmulatedDevice&) = delete;

  void plug();
  void unplug(Utime now, double seconds);
  // Reads host bytes, replugs when due, then lets the protocol write what is due.
  void poll(Utime now);
  const std::string& name() const { return name_; }
  int64_t faultsInjected() const { return faults_injected_; }

  // Simulator outputs; a device overrides those it turns into bytes.
  virtual void onScan(const LaserScan&, Utime) {}
  virtual void onTicks(const sim::WheelTicks&, Utime) {}
  virtual void onImu(const sim::ImuSample&, Utime) {}
  virtual void onGps(const sim::GpsFix&, Utime) {}

 protected:
  virtual void onHostBytes(const std::vector<uint8_t>&, Utime) {}
  virtual void onPoll(Utime) {}
  // A power cycle: the device forgets everything the host told it.
  virtual void onPowerUp() {}
  // Every poll while unplugged (and so without power).
  virtual void onUnpluggedPoll(Utime) {}
  // Sends one frame through the fault injector; false while unplugged.
  bool send(const std::vector<uint8_t>& frame);
  bool plugged() const { return pty_.isOpen(); }
  bus::Bus& bus_;

 private:
  std::string name_, link_path_;
  FaultOptions faults_;
  PseudoTerminal pty_;
  std::mt19937 rng_;
  Utime replug_at_ = 0;
  int64_t faults_injected_ = 0;
};

}  // namespace cairn::drivers
