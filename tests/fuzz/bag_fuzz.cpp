// ROS bag v2.0 (libs/io/bag_reader): every record and chunk, then each message decoded
// as every ROS type cairn-import reads, whatever its connection claims.

#include "fuzz_files.h"
#include "io/bag_reader.h"
#include "io/ros_messages.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = cairn::fuzz::writeFile("input.bag", data, size);
  try {
    cairn::io::BagReader reader(path);
    while (auto message = reader.next()) {
      cairn::io::ros::LaserScan scan;
      cairn::io::ros::Odometry odom;
      cairn::io::ros::Imu imu;
      cairn::io::ros::NavSatFix fix;
      cairn::io::ros::TfMessage tf;
      (void)cairn::io::ros::decode(message->data, &scan);
      (void)cairn::io::ros::decode(message->data, &odom);
      (void)cairn::io::ros::decode(message->data, &imu);
      (void)cairn::io::ros::decode(message->data, &fix);
      (void)cairn::io::ros::decode(message->data, &tf);
    }
  } catch (const std::runtime_error&) {
    // Not a bag at all (no magic): refused with a message, as the importer reports it.
  }
  return 0;
}
