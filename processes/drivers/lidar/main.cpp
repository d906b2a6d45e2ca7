// cairn-lidar-driver: an RPLIDAR A1/A2/A3 on a serial port -> LIDAR_SCAN, one message
// per revolution, stamped from the host clock. Survives unplugging, garbage on the
// line and devices that stop answering; bad frames show in STATUS_LIDAR_DRIVER.

#include <memory>

#include "bus/msg_conversion.h"
#include "bus/runtime.h"
#include "lidar_options.h"
#include "rplidar_session.h"

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "lidar-driver", "an RPLIDAR A1/A2/A3 on a serial port, one scan per revolution",
    {},
    {"LIDAR_SCAN"},
    cairn::bus::kLiveOnly};

int main(int argc, char** argv) {
  using namespace cairn;
  return bus::runProcess(argc, argv, kInfo, [](bus::Runtime& rt) {
    const auto options = rt.loadOptions<drivers::LidarDriverOptions>();
    auto driver = std::make_shared<drivers::SerialDriver>(rt, options.driver, options.channel);
    auto session = std::make_shared<drivers::RplidarSession>(*driver, options.session, options.revolution,
                                                             options.driver.latency_correction_s);
    session->on_scan = [&rt, options](const LaserScan& scan) {
      rt.bus().publish(options.channel, bus::toMsg(scan, options.frame_id));
    };
    drivers::attachSession(rt, driver, session);
    driver->start();
  });
}
