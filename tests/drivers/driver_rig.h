#pragma once

// An emulator and a driver as child processes on a private LCM port, with their config
// files in a temporary folder, and a bus on which the test watches both.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bus/lcm_bus.h"
#include "cairn/process_status_t.hpp"
#include "support/process.h"

namespace cairn::testing {

class DriverRig {
 public:
  explicit DriverRig(const std::string& name);
  ~DriverRig();

  // Writes a YAML file in the rig's folder; "@SRC@" becomes the source tree.
  std::string writeConfig(const std::string& file, const std::string& yaml);
  // Starts the emulator for `devices` with the given fault probabilities.
  void startEmulator(const std::string& devices, double garbage = 0.0, double bit_flips = 0.0,
                     const std::string& extra_yaml = "");
  // Starts cairn-<driver>-driver with a config extending configs/drivers/<driver>_emulated.yaml,
  // on the rig's pty and without latency correction (stamps compare with EMU_* directly).
  // overrides_yaml must not have a driver: section.
  void startDriver(const std::string& driver, const std::string& overrides_yaml = "");
  ChildProcess& emulator() { return *emulator_; }
  ChildProcess& driver() { return *driver_; }

  bus::LcmBus& bus() { return bus_; }
  void pump() { bus_.handle(20); }
  bool waitFor(const std::function<bool()>& done, double seconds);
  // The latest status of a process (STATUS_<NAME>), and counters of one of its channels.
  const cairn::process_status_t* status(const std::string& channel) const;
  int64_t dropped(const std::string& status_channel, const std::string& channel) const;
  const std::string& dir() const { return dir_; }
  std::string devicePath(const std::string& device) const { return dir_ + "/dev/" + device; }

 private:
  std::string dir_, url_;
  bus::LcmBus bus_;
  std::unique_ptr<ChildProcess> emulator_, driver_;
  std::map<std::string, cairn::process_status_t> statuses_;
};

}  // namespace cairn::testing
