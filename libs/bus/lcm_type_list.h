#pragma once

// Every cairn LCM type, for the tests that check all of them (the schema walker's and
// cairn-spy's): checkTypes<CAIRN_LCM_TYPES>(). A new .lcm file goes in this list; those
// tests compare its length with the schemas embedded from lcmtypes/.

#include "cairn/camera_marker_t.hpp"
#include "cairn/camera_markers_t.hpp"
#include "cairn/channel_status_t.hpp"
#include "cairn/fusion_input_status_t.hpp"
#include "cairn/fusion_status_t.hpp"
#include "cairn/goal_t.hpp"
#include "cairn/gps_fix_t.hpp"
#include "cairn/image_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/localization_status_t.hpp"
#include "cairn/marker_localizer_status_t.hpp"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/odometry_estimate_t.hpp"
#include "cairn/path_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pm_command_order_t.hpp"
#include "cairn/pm_command_status_t.hpp"
#include "cairn/pm_deputy_info_t.hpp"
#include "cairn/pm_orders_t.hpp"
#include "cairn/pm_output_t.hpp"
#include "cairn/pm_sheriff_command_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/pose2_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/scan_features_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "cairn/sonar_ranges_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "cairn/trajectory_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "cairn/wheel_ticks_t.hpp"

#define CAIRN_LCM_TYPES \
  camera_marker_t, camera_markers_t, channel_status_t, fusion_input_status_t, fusion_status_t, goal_t, \
  gps_fix_t, image_t, imu_t, laser_scan_t, localization_status_t, marker_localizer_status_t, \
  occupancy_grid_t, odometry_estimate_t, path_t, planner_status_t, pm_command_order_t, pm_command_status_t, \
  pm_deputy_info_t, pm_orders_t, pm_output_t, pm_sheriff_command_t, pose2_stamped_t, pose2_t, \
  process_status_t, scan_features_t, slam_status_t, sonar_ranges_t, static_transform_t, trajectory_t, \
  twist_command_t, wheel_odometry_t, wheel_ticks_t
