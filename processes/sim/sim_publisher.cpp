#include "sim_publisher.h"

#include <algorithm>

#include "bus/msg_conversion.h"
#include "cairn/gps_fix_t.hpp"
#include "cairn/imu_t.hpp"
#include "cairn/sonar_ranges_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "cairn/wheel_ticks_t.hpp"

namespace cairn::sim {
namespace {

void diagonal(double* matrix9, double value) {
  std::fill(matrix9, matrix9 + 9, 0.0);
  matrix9[0] = matrix9[4] = matrix9[8] = value;
}

}  // namespace

void SimPublisher::onScan(const LaserScan& scan) { bus_.publish("LIDAR_SCAN", bus::toMsg(scan, "laser")); }

void SimPublisher::onTicks(const WheelTicks& ticks) {
  cairn::wheel_ticks_t msg;
  msg.utime = ticks.utime;
  msg.left_ticks = ticks.left_ticks;
  msg.right_ticks = ticks.right_ticks;
  msg.ticks_per_revolution = ticks.ticks_per_revolution;
  msg.left_pwm = static_cast<float>(ticks.left_pwm);
  msg.right_pwm = static_cast<float>(ticks.right_pwm);
  bus_.publish("WHEEL_TICKS", msg);
}

void SimPublisher::onOdometry(const WheelOdometrySample& odometry) {
  cairn::wheel_odometry_t msg;
  msg.utime = odometry.utime;
  msg.frame_id = "odom";
  msg.child_frame_id = "base_link";
  msg.x_m = odometry.T_odom_base.x();
  msg.y_m = odometry.T_odom_base.y();
  msg.yaw_rad = odometry.T_odom_base.yaw();
  msg.vx_mps = odometry.vx_mps;
  msg.vy_mps = 0.0;
  msg.yaw_rate_radps = odometry.yaw_rate_radps;
  diagonal(msg.pose_covariance, 0.0);
  diagonal(msg.twist_covariance, 0.0);
  bus_.publish("ODOM_WHEEL", msg);
}

void SimPublisher::onImu(const ImuSample& imu) {
  cairn::imu_t msg;
  msg.utime = imu.utime;
  msg.frame_id = "imu";
  msg.has_orientation = false;
  std::fill(std::begin(msg.orientation_wxyz), std::end(msg.orientation_wxyz), 0.0);
  msg.orientation_wxyz[0] = 1.0;
  std::copy(imu.angular_velocity_radps, imu.angular_velocity_radps + 3, msg.angular_velocity_radps);
  std::copy(imu.linear_acceleration_mps2, imu.linear_acceleration_mps2 + 3, msg.linear_acceleration_mps2);
  diagonal(msg.orientation_covariance, -1.0);  // ROS convention: -1 marks "not provided"
  diagonal(msg.angular_velocity_covariance, imu.gyro_noise_radps * imu.gyro_noise_radps);
  diagonal(msg.linear_acceleration_covariance, imu.accel_noise_mps2 * imu.accel_noise_mps2);
  bus_.publish("IMU", msg);
}

void SimPublisher::onGps(const GpsFix& fix) {
  cairn::gps_fix_t msg;
  msg.utime = fix.utime;
  msg.frame_id = "gps";
  msg.status = 0;
  msg.latitude_deg = fix.latitude_deg;
  msg.longitude_deg = fix.longitude_deg;
  msg.altitude_m = fix.altitude_m;
  diagonal(msg.position_covariance_m2, fix.sigma_m * fix.sigma_m);
  msg.covariance_type = 2;
  bus_.publish("GPS", msg);
}

void SimPublisher::onGroundTruth(const GroundTruth& truth) {
  bus_.publish("GROUND_TRUTH", bus::toStampedMsg(truth.utime, "world", "base_link", truth.T_world_base));
}

}  // namespace cairn::sim

namespace cairn::sim {

void SimPublisher::onSonar(const SonarReading& sonar) {
  cairn::sonar_ranges_t msg;
  msg.utime = sonar.utime;
  msg.range_min_m = sonar.range_min_m;
  msg.range_max_m = sonar.range_max_m;
  msg.fov_rad = sonar.fov_rad;
  msg.ranges_m = sonar.ranges_m;
  for (const Pose2& T : sonar.T_base_sonar) {
    msg.angle_rad.push_back(static_cast<float>(T.yaw()));
    msg.x_m.push_back(static_cast<float>(T.x()));
    msg.y_m.push_back(static_cast<float>(T.y()));
  }
  msg.num_sonars = static_cast<int32_t>(msg.ranges_m.size());
  bus_.publish("SONAR", msg);
}

}  // namespace cairn::sim
