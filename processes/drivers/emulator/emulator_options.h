#pragma once

#include <string>
#include <vector>

#include "core/options.h"
#include "drivers/pwm_map.h"

namespace cairn::drivers {

// Line faults the emulator injects into what it sends, per frame written.
struct FaultOptions {
  double garbage_probability = 0.0;   // insert 1..24 random bytes before a frame
  double bit_flip_probability = 0.0;  // flip one random bit of a frame
  int seed = 1;
  template <class V> void visit(V& v) {
    v("garbage_probability", garbage_probability, options::Range(0.0, 1.0));
    v("bit_flip_probability", bit_flip_probability, options::Range(0.0, 1.0));
    v("seed", seed, options::AtLeast(0));
  }
};

struct LidarEmulatorOptions {
  // The emulated RPLIDAR is mounted upside down with its 0° mark backwards, so that its
  // clockwise device angle runs with the simulator's counter-clockwise sweep and a
  // revolution starts where the simulated sweep starts (the driver config mirrors this).
  bool upside_down = true;
  double angle_offset_deg = 180.0;
  int model = 0x28;  // A2M8
  template <class V> void visit(V& v) {
    v("upside_down", upside_down);
    v("angle_offset_deg", angle_offset_deg, options::Range(-360.0, 360.0));
    v("model", model, options::Range(0, 255));
  }
};

struct BaseEmulatorOptions {
  PwmMapOptions pwm_map;
  std::string idle = "stop";  // without host commands: "stop", or "route" (the simulator's route drives)
  template <class V> void visit(V& v) {
    v("pwm_map", pwm_map);
    v("idle", idle, options::OneOf{"stop", "route"});
  }
};

struct GpsEmulatorOptions {
  std::string talker = "GN";
  int quality = 1;
  int satellites = 9;
  double uere_m = 3.0;  // HDOP sent = simulated sigma / UERE
  template <class V> void visit(V& v) {
    v("talker", talker);
    v("quality", quality, options::Range(0, 8));
    v("satellites", satellites, options::Range(0, 99));
    v("uere_m", uere_m, options::Range(0.001, 100.0));
  }
};

struct EmulatorOptions {
  std::string sim_config = "configs/drivers/emulator_sim.yaml";
  std::string link_dir = "/tmp/cairn-devices";  // pty links <link_dir>/<device>
  std::vector<std::string> devices{"lidar", "base", "imu", "gps"};
  double unplug_s = 1.0;  // SIGUSR1 unplugs every device for this long
  FaultOptions faults;
  LidarEmulatorOptions lidar;
  BaseEmulatorOptions base;
  GpsEmulatorOptions gps;
  template <class V> void visit(V& v) {
    v("sim_config", sim_config);
    v("link_dir", link_dir);
    v("devices", devices);
    v("unplug_s", unplug_s, options::Range(0.0, 600.0));
    v("faults", faults);
    v("lidar", lidar);
    v("base", base);
    v("gps", gps);
  }
  bool isValid(std::string* error) const {
    for (const auto& d : devices) {
      if (d != "lidar" && d != "base" && d != "imu" && d != "gps") {
        *error = "devices: unknown device '" + d + "' (lidar, base, imu, gps)";
        return false;
      }
    }
    return true;
  }
};

}  // namespace cairn::drivers
