#pragma once

#include <string>
#include <vector>

#include "core/options.h"
#include "sim/effects.h"
#include "sim/inertial_model.h"
#include "sim/lidar_model.h"
#include "sim/people.h"
#include "sim/robot_model.h"
#include "sim/route.h"
#include "sim/sonar_model.h"

namespace cairn::sim {

struct WorldOptions {
  std::string segments_file;  // "x1 y1 x2 y2" lines, or
  std::string map_yaml;       // a map_server PGM+YAML map; exactly one is set
  template <class V> void visit(V& v) {
    v("segments_file", segments_file);
    v("map_yaml", map_yaml);
  }
  bool isValid(std::string* error) const {
    if (segments_file.empty() != map_yaml.empty()) return true;
    *error = "set exactly one of segments_file and map_yaml";
    return false;
  }
};

struct SimOptions {
  int seed = 1;
  double physics_rate_hz = 1000.0;
  double encoder_rate_hz = 50.0;
  double ground_truth_rate_hz = 50.0;
  double cmd_timeout_s = 0.5;
  options::XyYaw initial_pose_xyyaw{0.0, 0.0, 0.0};
  WorldOptions world;
  RobotOptions robot;
  LidarOptions lidar;
  ImuOptions imu;
  GpsOptions gps;
  SonarOptions sonar;
  RouteOptions route;
  EffectsOptions effects;
  std::vector<Person> people;  // walking through the world (none by default)
  template <class V> void visit(V& v) {
    v("seed", seed, options::AtLeast(0));
    v("physics_rate_hz", physics_rate_hz, options::Range(10.0, 100000.0));
    v("encoder_rate_hz", encoder_rate_hz, options::Range(0.1, 10000.0));
    v("ground_truth_rate_hz", ground_truth_rate_hz, options::Range(0.1, 10000.0));
    v("cmd_timeout_s", cmd_timeout_s, options::Range(0.01, 60.0));
    v("initial_pose_xyyaw", initial_pose_xyyaw);
    v("world", world);
    v("robot", robot);
    v("lidar", lidar);
    v("imu", imu);
    v("gps", gps);
    v("sonar", sonar);
    v("route", route);
    v("effects", effects);
    v("people", people);
  }
  bool isValid(std::string* error) const {
    if (effects.unstamped_sweep_s * lidar.spec().rate_hz <= 1.0) return true;
    *error = "effects.unstamped_sweep_s is longer than the lidar's scan period";
    return false;
  }
};

}  // namespace cairn::sim
