#include "io/ros_messages.h"

#include <cmath>

#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

TEST_CASE("LaserScan decodes what rosbag wrote, and nothing shorter or longer") {
  ros::LaserScan scan;
  scan.header = {7, 976052896784509000LL, "laser"};
  scan.angle_min = -1.5f;
  scan.angle_max = 1.5f;
  scan.angle_increment = 0.5f;
  scan.range_max = 80.0f;
  scan.ranges = {1.0f, 2.0f, NAN, 81.83f, 3.0f, 4.0f, 5.0f};
  Bytes bytes = encode(scan);
  ros::LaserScan out;
  REQUIRE(ros::decode(bytes, &out));
  CHECK(out.header.stamp_ns == 976052896784509000LL);
  CHECK(out.header.frame_id == "laser");
  CHECK(out.ranges.size() == 7);
  CHECK(std::isnan(out.ranges[2]));
  CHECK(out.intensities.empty());
  bytes.push_back(0);
  CHECK_FALSE(ros::decode(bytes, &out));
  bytes.resize(bytes.size() - 6);
  CHECK_FALSE(ros::decode(bytes, &out));
}

TEST_CASE("Odometry, Imu, NavSatFix and TFMessage decode their fields") {
  ros::Odometry odom;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  odom.position = {1, 2, 0};
  odom.orientation = {0, 0, std::sin(0.25), std::cos(0.25)};
  odom.twist_covariance[35] = 3.0;
  ros::Odometry odom_out;
  REQUIRE(ros::decode(encode(odom), &odom_out));
  CHECK(odom_out.child_frame_id == "base_link");
  CHECK(ros::yawOf(odom_out.orientation) == Approx(0.5));
  CHECK(odom_out.twist_covariance[35] == 3.0);

  ros::Imu imu;
  imu.angular_velocity = {0.1, 0.2, 0.3};
  imu.linear_acceleration_covariance[8] = 9.0;
  ros::Imu imu_out;
  REQUIRE(ros::decode(encode(imu), &imu_out));
  CHECK(imu_out.angular_velocity.z == 0.3);
  CHECK(imu_out.linear_acceleration_covariance[8] == 9.0);

  ros::NavSatFix fix;
  fix.status = -1;
  fix.latitude = 41.5;
  fix.position_covariance_type = 2;
  ros::NavSatFix fix_out;
  REQUIRE(ros::decode(encode(fix), &fix_out));
  CHECK(fix_out.status == -1);
  CHECK(fix_out.latitude == 41.5);
  CHECK(fix_out.position_covariance_type == 2);

  ros::TransformStamped t;
  t.header.frame_id = "base_link";
  t.child_frame_id = "laser";
  t.translation = {0.04, 0, 0};
  ros::TfMessage tf_out;
  REQUIRE(ros::decode(encode(ros::TfMessage{t, t}), &tf_out));
  REQUIRE(tf_out.size() == 2);
  CHECK(tf_out[1].child_frame_id == "laser");
  CHECK(tf_out[1].translation.x == 0.04);
}

TEST_CASE("a huge array count in damaged data fails instead of allocating") {
  RosWriter w;
  w.putHeader({}).put(0.f).put(0.f).put(0.f).put(0.f).put(0.f).put(0.f).put(0.f).put(uint32_t{0xfffffff0});
  ros::LaserScan out;
  CHECK_FALSE(ros::decode(w.bytes, &out));
  ros::TfMessage tf;
  CHECK_FALSE(ros::decode(RosWriter().put(uint32_t{0xffffffff}).bytes, &tf));
}
