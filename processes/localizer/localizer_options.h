#pragma once

#include <string>
#include <vector>

#include "core/options.h"
#include "localization/localizer_factory.h"

namespace cairn::localizer {

// The channels every localizer mode reads and writes (flat keys under `process:`).
struct LocalizerChannels {
  std::string odometry_channel = "ODOM_WHEEL";
  std::string odometry_type = "wheel_odometry_t";  // or pose2_stamped_t (cairn-fusion's POSE_ODOM)
  std::string initial_pose_channel = "INITIAL_POSE";
  std::string pose_channel = "POSE_LOCALIZED";
  std::string correction_channel = "TF_MAP_ODOM";
  std::string status_channel = "LOCALIZATION_STATUS";
  template <class V> void visitChannels(V& v) {
    v("odometry_channel", odometry_channel);
    v("odometry_type", odometry_type, options::OneOf{"wheel_odometry_t", "pose2_stamped_t"});
    v("initial_pose_channel", initial_pose_channel);
    v("pose_channel", pose_channel);
    v("correction_channel", correction_channel);
    v("status_channel", status_channel);
  }
};

struct ProcessOptions : LocalizerChannels {
  std::string map_file;  // map_server PGM+YAML or a cairn-mapper --save-state file (see localization::loadMap)
  std::string scan_channel = "LIDAR_SCAN";
  options::XyYaw lidar_mount_xyyaw{0.0, 0.0, 0.0};  // T_base_laser
  std::string start = "global";  // "global": search the whole map; "pose": initial_pose_xyyaw; "wait": INITIAL_POSE
  options::XyYaw initial_pose_xyyaw{0.0, 0.0, 0.0};
  // Initial-pose uncertainty, also for an INITIAL_POSE whose covariance is all zero (the dashboard's).
  std::vector<double> initial_sigma_xyyaw{0.5, 0.5, 0.26};
  double max_odometry_gap_s = 0.5;  // a scan further than this from any odometry is dropped
  // The loaded map, published on map_channel (as occupancy_grid_t, the mapper's MAP) so that the
  // dashboard and the planner see what the robot localizes on, as Nav2's map_server serves it.
  // LCM has no latched topics: live, it goes out at start and again every map_period_s for late
  // subscribers; offline, once (at the first timer tick), so the output log holds it. "" = never.
  std::string map_channel = "MAP";
  double map_period_s = 5.0;
  template <class V> void visit(V& v) {
    v("map_file", map_file);
    v("map_channel", map_channel);
    v("map_period_s", map_period_s, options::Range(0.5, 3600.0));
    v("scan_channel", scan_channel);
    visitChannels(v);
    v("lidar_mount_xyyaw", lidar_mount_xyyaw);
    v("start", start, options::OneOf{"global", "pose", "wait"});
    v("initial_pose_xyyaw", initial_pose_xyyaw);
    v("initial_sigma_xyyaw", initial_sigma_xyyaw, options::Size(3));
    v("max_odometry_gap_s", max_odometry_gap_s, options::Range(0.0, 60.0));
  }
};

// A localizer config: the localization keys plus this process's.
struct LocalizerProcessOptions {
  localization::LocalizerOptions localizer;
  ProcessOptions process;
  template <class V> void visit(V& v) {
    localizer.visit(v);
    v("process", process);
  }
};

}  // namespace cairn::localizer
