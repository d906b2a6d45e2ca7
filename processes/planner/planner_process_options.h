#pragma once

#include <string>
#include <vector>

#include "core/options.h"
#include "planning/navigator_options.h"

namespace cairn::planner {

struct ChannelOptions {
  std::string map = "MAP";
  std::string goal = "GOAL";
  std::string pose = "POSE_MAP";
  // pose2_stamped_t (POSE_MAP from the mapper, POSE_ODOM from fusion) or
  // wheel_odometry_t (ODOM_WHEEL when the map is in the odom frame, e.g. the simulator)
  std::string pose_type = "pose2_stamped_t";
  std::string scan = "LIDAR_SCAN";
  std::string sonar = "SONAR";  // sonar_ranges_t; none published: the guard stays idle
  std::string path = "PATH";
  std::string cmd_vel = "CMD_VEL";
  std::string status = "PLANNER_STATUS";
  template <class V> void visit(V& v) {
    v("map", map);
    v("goal", goal);
    v("pose", pose);
    v("pose_type", pose_type, options::OneOf{"pose2_stamped_t", "wheel_odometry_t"});
    v("scan", scan);
    v("sonar", sonar);
    v("path", path);
    v("cmd_vel", cmd_vel);
    v("status", status);
  }
};

struct PlannerProcessOptions {
  std::string map_file;  // a map_server PGM+YAML; empty: the map comes on channels.map
  double control_rate_hz = 20.0;
  options::XyYaw lidar_mount_xyyaw{0.1, 0.0, 0.0};  // T_base_laser
  ChannelOptions channels;
  planning::NavigatorOptions navigator;
  template <class V> void visit(V& v) {
    v("map_file", map_file);
    v("control_rate_hz", control_rate_hz, options::Range(1.0, 1000.0));
    v("lidar_mount_xyyaw", lidar_mount_xyyaw);
    v("channels", channels);
    v("navigator", navigator);
  }
};

}  // namespace cairn::planner
