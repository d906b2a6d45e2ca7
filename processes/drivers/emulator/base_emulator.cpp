#include "base_emulator.h"

#include <cstdlib>

#include "cairn/wheel_ticks_t.hpp"

namespace cairn::drivers {

BaseEmulator::BaseEmulator(const std::string& link_path, BaseEmulatorOptions options, double track_width_m,
                           int ticks_per_revolution, int telemetry_rate_hz, FaultOptions faults, bus::Bus& bus,
                           sim::Simulator& simulator)
    : EmulatedDevice("base", link_path, faults, bus),
      options_(options),
      pwm_map_(options.pwm_map),
      track_width_m_(track_width_m),
      ticks_per_revolution_(ticks_per_revolution),
      telemetry_rate_hz_(telemetry_rate_hz),
      simulator_(simulator) {}

void BaseEmulator::onPowerUp() {
  decoder_ = base::FrameDecoder();
  left_duty_ = right_duty_ = 0;
  commanded_ = watchdog_tripped_ = false;
  boot_ = 0;
  restart_counters_ = true;
}

void BaseEmulator::onHostBytes(const std::vector<uint8_t>& bytes, Utime now) {
  std::vector<base::Frame> frames;
  decoder_.feed(bytes.data(), bytes.size(), now, &frames);
  for (const auto& frame : frames) {
    if (const auto* pwm = std::get_if<base::SetPwm>(&frame.message)) {
      left_duty_ = std::clamp<int16_t>(pwm->left, -base::kFullDuty, base::kFullDuty);
      right_duty_ = std::clamp<int16_t>(pwm->right, -base::kFullDuty, base::kFullDuty);
      watchdog_ms_ = pwm->watchdog_ms;
      last_command_ = now;
      commanded_ = true;
      watchdog_tripped_ = false;
    } else if (std::holds_alternative<base::Stop>(frame.message)) {
      left_duty_ = right_duty_ = 0;
      commanded_ = false;
    } else if (std::holds_alternative<base::GetInfo>(frame.message)) {
      base::Info info;
      info.ticks_per_revolution = static_cast<uint16_t>(ticks_per_revolution_);
      info.telemetry_rate_hz = static_cast<uint16_t>(telemetry_rate_hz_);
      info.name = "cairn-emulator";
      send(base::encode(info));
    }
  }
}

void BaseEmulator::onPoll(Utime now) {
  if (boot_ == 0) boot_ = now;
  if (commanded_ && watchdog_ms_ > 0 && now - last_command_ > static_cast<Utime>(watchdog_ms_) * 1000) {
    left_duty_ = right_duty_ = 0;
    commanded_ = false;
    watchdog_tripped_ = true;
  }
  if (!commanded_ && options_.idle == "route") return;  // the simulator's route drives
  const double left = pwm_map_.speedOf(left_duty_), right = pwm_map_.speedOf(right_duty_);
  simulator_.command(now, 0.5 * (left + right), (right - left) / track_width_m_);
}

void BaseEmulator::onUnpluggedPoll(Utime now) {
  // No power, no torque: the robot rolls to a stop (unless the route stands in for a driver).
  if (options_.idle == "stop") simulator_.command(now, 0.0, 0.0);
}

void BaseEmulator::onTicks(const sim::WheelTicks& ticks, Utime now) {
  if (!plugged()) return;
  if (boot_ == 0) boot_ = now;
  if (restart_counters_) {  // a microcontroller counts from 0 after power-up
    left_offset_ = ticks.left_ticks;
    right_offset_ = ticks.right_ticks;
    restart_counters_ = false;
  }
  const int64_t left = ticks.left_ticks - left_offset_, right = ticks.right_ticks - right_offset_;
  base::Telemetry t;
  t.device_time_ms = static_cast<uint32_t>((now - boot_) / 1000);
  // The microcontroller counts in 32 bits and wraps; the host unwraps.
  t.left_ticks = static_cast<int32_t>(static_cast<uint32_t>(left));
  t.right_ticks = static_cast<int32_t>(static_cast<uint32_t>(right));
  t.left_current_ma = static_cast<int16_t>(60 + std::abs(left_duty_) * 2);
  t.right_current_ma = static_cast<int16_t>(60 + std::abs(right_duty_) * 2);
  t.left_pwm = left_duty_;
  t.right_pwm = right_duty_;
  t.flags = watchdog_tripped_ ? 0x01 : 0x00;
  send(base::encode(t));
  cairn::wheel_ticks_t msg;
  msg.utime = now;
  msg.left_ticks = left;  // the device's counters, as sent (before 32-bit wrapping)
  msg.right_ticks = right;
  msg.ticks_per_revolution = ticks_per_revolution_;
  msg.left_pwm = static_cast<float>(left_duty_) / base::kFullDuty;
  msg.right_pwm = static_cast<float>(right_duty_) / base::kFullDuty;
  bus_.publish("EMU_WHEEL_TICKS", msg);
}

}  // namespace cairn::drivers
