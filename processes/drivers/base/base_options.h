#pragma once

#include <string>

#include "core/options.h"
#include "drivers/pwm_map.h"
#include "sensors/wheel_odometry.h"
#include "serial_driver.h"

namespace cairn::drivers {

struct BaseDriverOptions {
  SerialDriverOptions driver;
  sensors::DiffDriveParameters odometry;  // for ODOM_WHEEL and the wheel speeds of CMD_VEL
  PwmMapOptions pwm_map;
  double cmd_timeout_s = 0.5;       // CMD_VEL older than this: STOP
  double command_period_s = 0.05;   // re-send the last command this often while it is fresh
  int device_watchdog_ms = 300;     // the base's own stop if the host goes quiet
  std::string cmd_channel = "CMD_VEL";
  std::string ticks_channel = "WHEEL_TICKS";
  std::string odometry_channel = "ODOM_WHEEL";
  template <class V> void visit(V& v) {
    v("driver", driver);
    v("odometry", odometry);
    v("pwm_map", pwm_map);
    v("cmd_timeout_s", cmd_timeout_s, options::Range(0.01, 60.0));
    v("command_period_s", command_period_s, options::Range(0.005, 10.0));
    v("device_watchdog_ms", device_watchdog_ms, options::Range(0, 60000));
    v("cmd_channel", cmd_channel);
    v("ticks_channel", ticks_channel);
    v("odometry_channel", odometry_channel);
  }
};

}  // namespace cairn::drivers
