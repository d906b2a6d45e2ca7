#pragma once

// Conversions from the plain structs of libs/io to cairn bus messages.

#include <string>
#include <vector>

#include "cairn/gps_fix_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/laser_scan_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "core/pose2.h"
#include "core/time.h"
#include "io/carmen_records.h"
#include "io/ros_messages.h"

namespace cairn::import {

// ROS stamps are nanoseconds; bus utime is microseconds (rounded to nearest).
Utime nsToUtime(int64_t ns);

cairn::laser_scan_t toMsg(const io::ros::LaserScan& scan);
cairn::wheel_odometry_t toMsg(const io::ros::Odometry& odom);
cairn::imu_t toMsg(const io::ros::Imu& imu);
cairn::gps_fix_t toMsg(const io::ros::NavSatFix& fix);

// Evenly spaced beams from start_angle_rad in steps of increment_rad, no time offsets.
cairn::laser_scan_t makeScan(Utime utime, const std::string& frame_id, const std::vector<double>& ranges_m,
                             double start_angle_rad, double increment_rad, float range_min_m, float range_max_m);
cairn::laser_scan_t toMsg(const io::CarmenLaser& laser, float range_max_m);
cairn::wheel_odometry_t toMsg(const io::CarmenOdom& odom);
cairn::wheel_odometry_t odomMsg(Utime utime, const Pose2& T_odom_base, double vx_mps, double yaw_rate_radps);

cairn::static_transform_t mountMsg(const std::string& frame_id, const std::string& child_frame_id,
                                   const Pose2& T_frame_child);

}  // namespace cairn::import
