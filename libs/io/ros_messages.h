#pragma once

// Plain structs for the ROS 1 messages cairn imports, and their deserialisation from
// the ROS wire format (little-endian, uint32-prefixed strings and arrays). Decoders
// return false on data that is too short or has trailing bytes.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cairn::io::ros {

struct Header {
  uint32_t seq = 0;
  int64_t stamp_ns = 0;
  std::string frame_id;
};

struct Vector3 {
  double x = 0, y = 0, z = 0;
};

struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
};

struct LaserScan {  // sensor_msgs/LaserScan
  Header header;
  float angle_min = 0, angle_max = 0, angle_increment = 0;
  float time_increment = 0, scan_time = 0;
  float range_min = 0, range_max = 0;
  std::vector<float> ranges;
  std::vector<float> intensities;
};

struct Odometry {  // nav_msgs/Odometry
  Header header;
  std::string child_frame_id;
  Vector3 position;
  Quaternion orientation;
  std::array<double, 36> pose_covariance{};
  Vector3 linear_velocity;
  Vector3 angular_velocity;
  std::array<double, 36> twist_covariance{};
};

struct Imu {  // sensor_msgs/Imu
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};

struct NavSatFix {  // sensor_msgs/NavSatFix
  Header header;
  int8_t status = 0;
  uint16_t service = 0;
  double latitude = 0, longitude = 0, altitude = 0;
  std::array<double, 9> position_covariance{};
  uint8_t position_covariance_type = 0;
};

struct TransformStamped {  // geometry_msgs/TransformStamped
  Header header;
  std::string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
};

using TfMessage = std::vector<TransformStamped>;  // tf2_msgs/TFMessage

bool decode(const std::vector<uint8_t>& data, LaserScan* out);
bool decode(const std::vector<uint8_t>& data, Odometry* out);
bool decode(const std::vector<uint8_t>& data, Imu* out);
bool decode(const std::vector<uint8_t>& data, NavSatFix* out);
bool decode(const std::vector<uint8_t>& data, TfMessage* out);

// Rotation about z of a quaternion (the planar heading).
double yawOf(const Quaternion& q);

}  // namespace cairn::io::ros
