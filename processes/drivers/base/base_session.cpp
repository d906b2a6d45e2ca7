#include "base_session.h"

#include <cmath>

#include <spdlog/spdlog.h>

namespace cairn::drivers {

BaseSession::BaseSession(SerialDriver& driver, BaseDriverOptions options)
    : driver_(driver), options_(options), pwm_map_(options.pwm_map), odometry_(options.odometry) {}

void BaseSession::connected(Utime now) {
  decoder_ = base::FrameDecoder();
  driver_.write(base::encode(base::Stop{}));
  driver_.write(base::encode(base::GetInfo{}));
  stopped_ = true;
  last_sent_ = now;
}

bool BaseSession::command(Utime now, double vx_mps, double yaw_rate_radps) {
  if (!std::isfinite(vx_mps) || !std::isfinite(yaw_rate_radps)) return false;
  const double half_track = 0.5 * options_.odometry.track_width_m;
  last_command_.left = pwm_map_.dutyOf(vx_mps - yaw_rate_radps * half_track);
  last_command_.right = pwm_map_.dutyOf(vx_mps + yaw_rate_radps * half_track);
  last_command_.watchdog_ms = static_cast<uint16_t>(options_.device_watchdog_ms);
  last_cmd_utime_ = now;
  stopped_ = false;
  sendCommand();
  last_sent_ = now;
  return true;
}

void BaseSession::sendCommand() { driver_.write(base::encode(last_command_)); }

void BaseSession::tick(Utime now) {
  if (stopped_) return;
  if (now - last_cmd_utime_ > secondsToUtime(options_.cmd_timeout_s)) {
    spdlog::warn("base: no {} for {} s: stopping", options_.cmd_channel, options_.cmd_timeout_s);
    driver_.write(base::encode(base::Stop{}));
    stopped_ = true;
    return;
  }
  if (now - last_sent_ >= secondsToUtime(options_.command_period_s)) {
    sendCommand();
    last_sent_ = now;
  }
}

void BaseSession::bytes(const std::vector<uint8_t>& data, Utime received) {
  std::vector<base::Frame> frames;
  decoder_.feed(data.data(), data.size(), received, &frames);
  for (const auto& frame : frames) {
    if (const auto* info = std::get_if<base::Info>(&frame.message)) {
      spdlog::info("base: '{}', protocol {}, {} ticks per revolution, telemetry {} Hz", info->name,
                   info->protocol_version, info->ticks_per_revolution, info->telemetry_rate_hz);
      if (info->ticks_per_revolution != options_.odometry.ticks_per_revolution) {
        spdlog::warn("base: the device counts {} ticks per revolution, the config says {}",
                     info->ticks_per_revolution, options_.odometry.ticks_per_revolution);
      }
      info_ = *info;
      continue;
    }
    const auto* telemetry = std::get_if<base::Telemetry>(&frame.message);
    if (!telemetry) continue;  // host-bound commands echoed back: ignore
    // A device clock that went backwards means the base rebooted and restarted its
    // counters: continue our totals instead of jumping back (or by a whole counter).
    if (have_device_time_ && telemetry->device_time_ms < last_device_time_ms_) {
      spdlog::warn("base: the device restarted (clock {} ms after {} ms); continuing the tick counts",
                   telemetry->device_time_ms, last_device_time_ms_);
      left_.rebase();
      right_.rebase();
    }
    have_device_time_ = true;
    last_device_time_ms_ = telemetry->device_time_ms;
    BaseReading reading;
    reading.utime = driver_.stamp(frame.utime);
    reading.left_ticks = left_.update(telemetry->left_ticks);
    reading.right_ticks = right_.update(telemetry->right_ticks);
    reading.telemetry = *telemetry;
    reading.T_odom_base = odometry_.update(reading.utime, reading.left_ticks, reading.right_ticks);
    reading.twist = odometry_.twist();
    last_telemetry_ = *telemetry;
    if (on_reading) on_reading(reading);
  }
}

void BaseSession::stop() {
  driver_.write(base::encode(base::Stop{}));
  stopped_ = true;
}

std::string BaseSession::describe() const {
  std::string s = stopped_ ? "stopped" : fmt::format("duty {} / {}", last_command_.left, last_command_.right);
  if (last_telemetry_.flags & 0x01) s += ", device watchdog";
  if (last_telemetry_.flags & 0x02) s += ", EMERGENCY STOP";
  if (last_telemetry_.flags & 0x04) s += ", motor fault";
  return s;
}

}  // namespace cairn::drivers
