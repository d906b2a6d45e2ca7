// cairn-demo: a robot driving a circle inside a round room, published as wheel
// odometry and lidar scans. It exists to exercise the bus, recording and replay
// end to end; the simulator (cairn-sim) is the real world model.

#include <cmath>

#include "bus/runtime.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "core/angles.h"

namespace {

struct DemoOptions {
  double rate_hz = 10.0;
  double room_radius_m = 5.0;
  double drive_radius_m = 2.0;
  double speed_mps = 0.5;
  int num_beams = 360;
  template <class V> void visit(V& v) {
    v("rate_hz", rate_hz, cairn::options::Range(0.1, 1000.0));
    v("room_radius_m", room_radius_m, cairn::options::Range(0.5, 100.0));
    v("drive_radius_m", drive_radius_m, cairn::options::Range(0.0, 100.0));
    v("speed_mps", speed_mps, cairn::options::Range(0.0, 10.0));
    v("num_beams", num_beams, cairn::options::Range(1, 10000));
  }
  bool isValid(std::string* error) const {
    if (drive_radius_m < room_radius_m) return true;
    *error = "drive_radius_m must be inside room_radius_m";
    return false;
  }
};

// Distance from p along unit direction d to a circle of radius r around the origin.
double rangeToCircle(double px, double py, double dx, double dy, double r) {
  const double b = px * dx + py * dy;
  const double c = px * px + py * py - r * r;
  return -b + std::sqrt(b * b - c);
}

}  // namespace

// What --help says.
const cairn::bus::ProcessInfo kInfo{
    "demo", "a robot driving a circle in a round room (wheel odometry and scans), to exercise the bus",
    {},
    {"ODOM_WHEEL", "LIDAR_SCAN"},
    cairn::bus::kReplaysLog | cairn::bus::kGenerates};

int main(int argc, char** argv) {
  int count = 0;
  return cairn::bus::runProcess(
      argc, argv, kInfo,
      [&count](cairn::bus::Runtime& rt) {
        const auto opts = rt.loadOptions<DemoOptions>();
        auto published = std::make_shared<int>(0);
        rt.every(1.0 / opts.rate_hz, [&rt, opts, published, count] {
          const double t = *published / opts.rate_hz;
          const double omega = opts.drive_radius_m > 0 ? opts.speed_mps / opts.drive_radius_m : 0.0;
          const double angle = omega * t;
          const double x = opts.drive_radius_m * std::sin(angle);
          const double y = opts.drive_radius_m * (1.0 - std::cos(angle));
          const double yaw = cairn::wrapAngle(angle);

          cairn::wheel_odometry_t odom{};
          odom.utime = rt.now();
          odom.frame_id = "odom";
          odom.child_frame_id = "base_link";
          odom.x_m = x;
          odom.y_m = y - opts.drive_radius_m;
          odom.yaw_rad = yaw;
          odom.vx_mps = opts.speed_mps;
          odom.yaw_rate_radps = omega;
          rt.bus().publish("ODOM_WHEEL", odom);

          cairn::laser_scan_t scan{};
          scan.utime = rt.now();
          scan.frame_id = "laser";
          scan.range_min_m = 0.1f;
          scan.range_max_m = static_cast<float>(2.5 * opts.room_radius_m);
          scan.scan_period_s = static_cast<float>(1.0 / opts.rate_hz);
          scan.num_beams = opts.num_beams;
          for (int i = 0; i < opts.num_beams; ++i) {
            const double beam = -cairn::kPi + 2.0 * cairn::kPi * i / opts.num_beams;
            const double r = rangeToCircle(x, y - opts.drive_radius_m, std::cos(yaw + beam), std::sin(yaw + beam),
                                           opts.room_radius_m);
            scan.ranges_m.push_back(static_cast<float>(r));
            scan.angles_rad.push_back(static_cast<float>(beam));
            scan.time_offset_s.push_back(static_cast<float>(scan.scan_period_s * i / opts.num_beams));
            scan.intensities.push_back(0.0f);
          }
          rt.bus().publish("LIDAR_SCAN", scan);
          if (++*published == count) rt.requestStop();
        });
      },
      [&count](CLI::App& app) { app.add_option("--count", count, "stop after this many scans (0: run forever)"); });
}
