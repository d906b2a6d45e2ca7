#include "to_msg.h"

#include <algorithm>

#include "plausible.h"

namespace cairn::import {
namespace {

// Picks the (x, y, yaw) block of a row-major 6x6 ROS covariance.
void planarCovariance(const std::array<double, 36>& in, double out[9]) {
  constexpr int kIndex[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = in[6 * kIndex[r] + kIndex[c]];
  }
}

void copy3(const io::ros::Vector3& v, double out[3]) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

}  // namespace

Utime nsToUtime(int64_t ns) { return (ns >= 0 ? ns + 500 : ns - 500) / 1000; }

cairn::laser_scan_t toMsg(const io::ros::LaserScan& scan) {
  cairn::laser_scan_t msg{};
  msg.utime = nsToUtime(scan.header.stamp_ns);
  msg.frame_id = scan.header.frame_id;
  msg.range_min_m = scan.range_min;
  msg.range_max_m = scan.range_max;
  msg.scan_period_s = scan.scan_time;
  msg.num_beams = static_cast<int32_t>(scan.ranges.size());
  msg.ranges_m = scan.ranges;
  const bool has_intensities = scan.intensities.size() == scan.ranges.size();
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    msg.angles_rad.push_back(scan.angle_min + static_cast<float>(i) * scan.angle_increment);
    msg.time_offset_s.push_back(static_cast<float>(i) * scan.time_increment);
    msg.intensities.push_back(has_intensities ? scan.intensities[i] : 0.0f);
  }
  return msg;
}

cairn::wheel_odometry_t toMsg(const io::ros::Odometry& odom) {
  cairn::wheel_odometry_t msg{};
  msg.utime = nsToUtime(odom.header.stamp_ns);
  msg.frame_id = odom.header.frame_id;
  msg.child_frame_id = odom.child_frame_id;
  msg.x_m = odom.position.x;
  msg.y_m = odom.position.y;
  msg.yaw_rad = io::ros::yawOf(odom.orientation);
  msg.vx_mps = odom.linear_velocity.x;
  msg.vy_mps = odom.linear_velocity.y;
  msg.yaw_rate_radps = odom.angular_velocity.z;
  planarCovariance(odom.pose_covariance, msg.pose_covariance);
  planarCovariance(odom.twist_covariance, msg.twist_covariance);
  return msg;
}

cairn::imu_t toMsg(const io::ros::Imu& imu) {
  cairn::imu_t msg{};
  msg.utime = nsToUtime(imu.header.stamp_ns);
  msg.frame_id = imu.header.frame_id;
  msg.has_orientation = imu.orientation_covariance[0] != -1.0;  // REP-145: -1 means no orientation
  msg.orientation_wxyz[0] = imu.orientation.w;
  msg.orientation_wxyz[1] = imu.orientation.x;
  msg.orientation_wxyz[2] = imu.orientation.y;
  msg.orientation_wxyz[3] = imu.orientation.z;
  copy3(imu.angular_velocity, msg.angular_velocity_radps);
  copy3(imu.linear_acceleration, msg.linear_acceleration_mps2);
  std::copy(imu.orientation_covariance.begin(), imu.orientation_covariance.end(), msg.orientation_covariance);
  std::copy(imu.angular_velocity_covariance.begin(), imu.angular_velocity_covariance.end(),
            msg.angular_velocity_covariance);
  std::copy(imu.linear_acceleration_covariance.begin(), imu.linear_acceleration_covariance.end(),
            msg.linear_acceleration_covariance);
  return msg;
}

cairn::gps_fix_t toMsg(const io::ros::NavSatFix& fix) {
  cairn::gps_fix_t msg{};
  msg.utime = nsToUtime(fix.header.stamp_ns);
  msg.frame_id = fix.header.frame_id;
  msg.status = fix.status;
  msg.latitude_deg = fix.latitude;
  msg.longitude_deg = fix.longitude;
  msg.altitude_m = fix.altitude;
  std::copy(fix.position_covariance.begin(), fix.position_covariance.end(), msg.position_covariance_m2);
  msg.covariance_type = static_cast<int8_t>(fix.position_covariance_type);
  return msg;
}

cairn::laser_scan_t makeScan(Utime utime, const std::string& frame_id, const std::vector<double>& ranges_m,
                             double start_angle_rad, double increment_rad, float range_min_m, float range_max_m) {
  cairn::laser_scan_t msg{};
  msg.utime = utime;
  msg.frame_id = frame_id;
  msg.range_min_m = range_min_m;
  msg.range_max_m = range_max_m;
  msg.num_beams = static_cast<int32_t>(ranges_m.size());
  for (size_t i = 0; i < ranges_m.size(); ++i) {
    msg.ranges_m.push_back(static_cast<float>(ranges_m[i]));
    msg.angles_rad.push_back(static_cast<float>(start_angle_rad + static_cast<double>(i) * increment_rad));
  }
  msg.time_offset_s.assign(ranges_m.size(), 0.0f);
  msg.intensities.assign(ranges_m.size(), 0.0f);
  return msg;
}

cairn::laser_scan_t toMsg(const io::CarmenLaser& laser, float range_max_m) {
  return makeScan(secondsToPlausibleUtime(laser.stamp.ipc_s), laser.rear ? "laser_rear" : "laser", laser.ranges_m,
                  laser.start_angle_rad, laser.angular_resolution_rad, 0.0f, range_max_m);
}

cairn::wheel_odometry_t odomMsg(Utime utime, const Pose2& T_odom_base, double vx_mps, double yaw_rate_radps) {
  cairn::wheel_odometry_t msg{};
  msg.utime = utime;
  msg.frame_id = "odom";
  msg.child_frame_id = "base_link";
  msg.x_m = T_odom_base.x();
  msg.y_m = T_odom_base.y();
  msg.yaw_rad = T_odom_base.yaw();
  msg.vx_mps = vx_mps;
  msg.yaw_rate_radps = yaw_rate_radps;
  return msg;
}

cairn::wheel_odometry_t toMsg(const io::CarmenOdom& odom) {
  return odomMsg(secondsToPlausibleUtime(odom.stamp.ipc_s), odom.T_odom_base, odom.tv_mps, odom.rv_radps);
}

cairn::static_transform_t mountMsg(const std::string& frame_id, const std::string& child_frame_id,
                                   const Pose2& T_frame_child) {
  cairn::static_transform_t msg{};
  msg.frame_id = frame_id;
  msg.child_frame_id = child_frame_id;
  msg.x_m = T_frame_child.x();
  msg.y_m = T_frame_child.y();
  msg.yaw_rad = T_frame_child.yaw();
  return msg;
}

}  // namespace cairn::import
