#pragma once

// The host side of the cairn base protocol (libs/drivers/BASE_PROTOCOL.md): telemetry
// in (ticks unwrapped to 64 bits, dead reckoning), velocity commands out as wheel
// duties through the PWM map, re-sent while fresh and replaced by STOP when CMD_VEL
// goes quiet for cmd_timeout_s.

#include <functional>
#include <optional>

#include "base_options.h"
#include "drivers/base_protocol.h"
#include "drivers/pwm_map.h"
#include "sensors/wheel_odometry.h"
#include "serial_driver.h"

namespace cairn::drivers {

struct BaseReading {
  Utime utime = 0;
  int64_t left_ticks = 0, right_ticks = 0;
  base::Telemetry telemetry;
  Pose2 T_odom_base;
  sensors::OdometryTwist twist;
};

class BaseSession {
 public:
  BaseSession(SerialDriver& driver, BaseDriverOptions options);

  std::function<void(const BaseReading&)> on_reading;

  void connected(Utime now);
  void bytes(const std::vector<uint8_t>& data, Utime received);
  void tick(Utime now);
  // A velocity command; false when not finite (the caller counts it as dropped).
  bool command(Utime now, double vx_mps, double yaw_rate_radps);
  void stop();
  std::string describe() const;
  int64_t badFrames() const { return decoder_.stats().badFrames() + decoder_.unknownTypes(); }
  bool stopped() const { return stopped_; }

 private:
  void sendCommand();
  SerialDriver& driver_;
  BaseDriverOptions options_;
  PwmMap pwm_map_;
  base::FrameDecoder decoder_;
  base::TickUnwrapper left_, right_;
  sensors::WheelOdometry odometry_;
  base::SetPwm last_command_;
  Utime last_cmd_utime_ = 0, last_sent_ = 0;
  bool stopped_ = true;
  std::optional<base::Info> info_;
  base::Telemetry last_telemetry_;
  uint32_t last_device_time_ms_ = 0;
  bool have_device_time_ = false;
};

}  // namespace cairn::drivers
