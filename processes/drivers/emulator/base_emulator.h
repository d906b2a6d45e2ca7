#pragma once

// The reference device side of the cairn base protocol (libs/drivers/BASE_PROTOCOL.md):
// SET_PWM duties through the PWM map become wheel speeds that drive the simulated
// robot; its encoder counts go back as TELEMETRY at the simulator's encoder rate; the
// watchdog stops the motors when the host goes quiet. Publishes EMU_WHEEL_TICKS.

#include <memory>

#include "drivers/base_protocol.h"
#include "drivers/pwm_map.h"
#include "emulated_device.h"
#include "sim/simulator.h"

namespace cairn::drivers {

class BaseEmulator : public EmulatedDevice {
 public:
  BaseEmulator(const std::string& link_path, BaseEmulatorOptions options, double track_width_m,
               int ticks_per_revolution, int telemetry_rate_hz, FaultOptions faults, bus::Bus& bus,
               sim::Simulator& simulator);
  void onTicks(const sim::WheelTicks& ticks, Utime now) override;

 protected:
  void onHostBytes(const std::vector<uint8_t>& bytes, Utime now) override;
  void onPoll(Utime now) override;
  void onPowerUp() override;
  void onUnpluggedPoll(Utime now) override;

 private:
  BaseEmulatorOptions options_;
  PwmMap pwm_map_;
  double track_width_m_;
  int ticks_per_revolution_, telemetry_rate_hz_;
  sim::Simulator& simulator_;
  base::FrameDecoder decoder_;
  int16_t left_duty_ = 0, right_duty_ = 0;
  uint16_t watchdog_ms_ = 0;
  Utime last_command_ = 0, boot_ = 0;
  bool commanded_ = false, watchdog_tripped_ = false, restart_counters_ = true;
  int64_t left_offset_ = 0, right_offset_ = 0;
};

}  // namespace cairn::drivers
