#include "bus/msg_conversion.h"

#include "testing/catch.h"

namespace cairn::bus {

TEST_CASE("poses survive conversion to messages and back") {
  const Pose2 T_map_base(1.5, -2.0, 0.3);
  CHECK(fromMsg(toMsg(T_map_base)).isApprox(T_map_base));
  const auto stamped = toStampedMsg(42, "map", "base_link", T_map_base);
  CHECK(stamped.utime == 42);
  CHECK(stamped.frame_id == "map");
  CHECK(stamped.child_frame_id == "base_link");
  CHECK(fromMsg(stamped).isApprox(T_map_base));
}

TEST_CASE("laser scans survive conversion, and inconsistent messages are refused") {
  LaserScan scan;
  scan.utime = 7;
  scan.range_min_m = 0.1f;
  scan.range_max_m = 10.0f;
  scan.ranges_m = {1.0f, 2.0f};
  scan.angles_rad = {-0.1f, 0.1f};
  scan.time_offset_s = {0.0f, 0.05f};
  auto msg = toMsg(scan, "laser");
  CHECK(msg.num_beams == 2);
  CHECK(msg.intensities.size() == 2);
  LaserScan back;
  REQUIRE(fromMsg(msg, &back));
  CHECK(back.ranges_m == scan.ranges_m);
  CHECK(back.time_offset_s == scan.time_offset_s);
  msg.num_beams = 3;
  CHECK_FALSE(fromMsg(msg, &back));
}

}  // namespace cairn::bus
