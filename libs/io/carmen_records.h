#pragma once

// Records of a CARMEN text log (http://carmen.sourceforge.net/doc/binary__loggerplayback.html):
// laser lines (FLASER, RLASER, ROBOTLASER1/2, RAWLASER1..4), ODOM and PARAM.

#include <string>
#include <variant>
#include <vector>

#include "core/pose2.h"

namespace cairn::io {

// Every CARMEN message ends with "ipc_timestamp ipc_hostname logger_timestamp"; very old
// logs have a single timestamp, then both stamps are equal and the host is empty.
struct CarmenStamp {
  double ipc_s = 0;
  std::string host;
  double logger_s = 0;
};

struct CarmenLaser {
  std::string tag;        // FLASER, RLASER, ROBOTLASER1, RAWLASER1 ...
  bool rear = false;      // RLASER, or ROBOTLASER2 / RAWLASER2 (the second laser)
  double start_angle_rad = 0;
  double fov_rad = 0;
  double angular_resolution_rad = 0;
  double max_range_m = 0;  // 0 when the line does not say (FLASER, RLASER)
  std::vector<double> ranges_m;
  std::vector<double> remissions;
  bool has_poses = false;  // RAWLASER lines carry no poses
  Pose2 T_odom_laser;      // FLASER "x y theta", ROBOTLASER "laser_pose"
  Pose2 T_odom_base;       // FLASER "odom_x odom_y odom_theta", ROBOTLASER "robot_pose"
  CarmenStamp stamp;
};

struct CarmenOdom {
  Pose2 T_odom_base;
  double tv_mps = 0;
  double rv_radps = 0;
  double accel_mps2 = 0;
  CarmenStamp stamp;
};

struct CarmenParam {
  std::string name;
  std::string value;
};

using CarmenRecord = std::variant<CarmenLaser, CarmenOdom, CarmenParam>;

}  // namespace cairn::io
