// cairn-base-driver: a motor base speaking the cairn base protocol on a serial port.
// CMD_VEL in (wheel duties through the configured PWM map, STOP when it goes quiet);
// WHEEL_TICKS and ODOM_WHEEL out, stamped from the host clock.

#include <algorithm>
#include <memory>

#include "base_session.h"
#include "bus/runtime.h"
#include "cairn/twist_command_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "cairn/wheel_ticks_t.hpp"

namespace {

cairn::wheel_odometry_t odometryMsg(const cairn::drivers::BaseReading& r) {
  cairn::wheel_odometry_t msg;
  msg.utime = r.utime;
  msg.frame_id = "odom";
  msg.child_frame_id = "base_link";
  msg.x_m = r.T_odom_base.x();
  msg.y_m = r.T_odom_base.y();
  msg.yaw_rad = r.T_odom_base.yaw();
  msg.vx_mps = r.twist.vx_mps;
  msg.vy_mps = 0.0;
  msg.yaw_rate_radps = r.twist.yaw_rate_radps;
  std::fill(std::begin(msg.pose_covariance), std::end(msg.pose_covariance), 0.0);
  std::fill(std::begin(msg.twist_covariance), std::end(msg.twist_covariance), 0.0);
  return msg;
}

}  // namespace

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "base-driver", "a motor base speaking the cairn base protocol on a serial port: wheel duties from CMD_VEL, odometry back",
    {"CMD_VEL"},
    {"WHEEL_TICKS", "ODOM_WHEEL"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  using namespace cairn;
  return bus::runProcess(argc, argv, kInfo, [](bus::Runtime& rt) {
    const auto options = rt.loadOptions<drivers::BaseDriverOptions>();
    auto driver = std::make_shared<drivers::SerialDriver>(rt, options.driver, options.ticks_channel);
    auto session = std::make_shared<drivers::BaseSession>(*driver, options);
    session->on_reading = [&rt, options](const drivers::BaseReading& r) {
      cairn::wheel_ticks_t ticks;
      ticks.utime = r.utime;
      ticks.left_ticks = r.left_ticks;
      ticks.right_ticks = r.right_ticks;
      ticks.ticks_per_revolution = options.odometry.ticks_per_revolution;
      ticks.left_pwm = static_cast<float>(r.telemetry.left_pwm) / drivers::base::kFullDuty;
      ticks.right_pwm = static_cast<float>(r.telemetry.right_pwm) / drivers::base::kFullDuty;
      rt.bus().publish(options.ticks_channel, ticks);
      rt.bus().publish(options.odometry_channel, odometryMsg(r));
    };
    rt.bus().subscribe<cairn::twist_command_t>(options.cmd_channel, [&rt, options, driver, session](
                                                                         const cairn::twist_command_t& cmd) {
      if (!driver->link().connected()) return;  // nothing to command; the base is stopped anyway
      if (!session->command(rt.now(), cmd.vx_mps, cmd.yaw_rate_radps)) {
        rt.bus().countDropped(options.cmd_channel, "not finite");
      }
    });
    drivers::attachSession(rt, driver, session);
    driver->start();
  });
}
