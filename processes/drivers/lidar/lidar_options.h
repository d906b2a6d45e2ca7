#pragma once

#include <string>

#include "core/options.h"
#include "drivers/revolution_assembler.h"
#include "serial_driver.h"

namespace cairn::drivers {

struct RplidarSessionOptions {
  std::string scan_mode = "standard";  // "standard" (SCAN) or "express" (legacy EXPRESS_SCAN)
  int motor_pwm = 660;                 // SET_MOTOR_PWM duty 0..1023 (A2/A3); A1 uses DTR
  double motor_spinup_s = 0.5;         // wait between motor start and scan request
  double response_timeout_s = 1.0;     // for GET_HEALTH / GET_INFO answers
  double scan_timeout_s = 1.0;         // no sample for this long restarts the scan
  template <class V> void visit(V& v) {
    v("scan_mode", scan_mode, options::OneOf{"standard", "express"});
    v("motor_pwm", motor_pwm, options::Range(0, 1023));
    v("motor_spinup_s", motor_spinup_s, options::Range(0.0, 10.0));
    v("response_timeout_s", response_timeout_s, options::Range(0.01, 10.0));
    v("scan_timeout_s", scan_timeout_s, options::Range(0.05, 60.0));
  }
};

struct LidarDriverOptions {
  SerialDriverOptions driver;
  RplidarSessionOptions session;
  RevolutionOptions revolution;
  std::string channel = "LIDAR_SCAN";
  std::string frame_id = "laser";
  template <class V> void visit(V& v) {
    v("driver", driver);
    v("session", session);
    v("revolution", revolution);
    v("channel", channel);
    v("frame_id", frame_id);
  }
};

}  // namespace cairn::drivers
