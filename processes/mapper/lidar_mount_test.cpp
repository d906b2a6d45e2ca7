#include "lidar_mount.h"

#include <limits>

#include "bus/memory_bus.h"
#include "testing/catch.h"

namespace cairn::mapper {
namespace {

cairn::static_transform_t transform(const std::string& parent, const std::string& child, double x, double yaw = 0.0) {
  cairn::static_transform_t msg{};
  msg.frame_id = parent;
  msg.child_frame_id = child;
  msg.x_m = x;
  msg.y_m = 0.0;
  msg.yaw_rad = yaw;
  return msg;
}

int64_t dropped(const bus::Bus& bus) {
  const bus::ChannelStats* stats = bus.stats("LIDAR_SCAN");
  return stats ? stats->dropped : 0;
}

TEST_CASE("the lidar mount comes from TF_STATIC over the bus when the config has none") {
  bus::MemoryBus bus;
  LidarMount mount(std::nullopt, "TF_STATIC");
  mount.subscribe(bus);
  CHECK(mount.forScan(bus, "LIDAR_SCAN", "laser") == nullptr);  // nothing yet: dropped and counted
  CHECK(dropped(bus) == 1);
  bus.publish("TF_STATIC", transform("odom", "laser", 9.0));      // not from base_link: ignored
  bus.publish("TF_STATIC", transform("base_link", "imu", 0.5));
  bus.publish("TF_STATIC", transform("base_link", "laser", 0.22, 0.01));
  bus.handleAll();
  const Pose2* found = mount.forScan(bus, "LIDAR_SCAN", "laser");
  REQUIRE(found != nullptr);
  CHECK(found->x() == 0.22);
  CHECK(found->yaw() == Approx(0.01));
  CHECK(mount.source() == "TF_STATIC (base_link -> laser)");
  CHECK(mount.scansWithoutMount() == 1);
  CHECK(mount.reportAtEnd("LIDAR_SCAN"));
  // Fixed once found: a later transform does not move the map's scans.
  mount.addStatic(transform("base_link", "laser", 0.5));
  CHECK(mount.forScan(bus, "LIDAR_SCAN", "laser")->x() == 0.22);
}

TEST_CASE("with one base_link child on TF_STATIC, scans in another frame take it, and with two, neither") {
  LidarMount only(std::nullopt, "TF_STATIC");
  only.addStatic(transform("base_link", "base_laser", 0.04));
  bus::MemoryBus bus;
  REQUIRE(only.forScan(bus, "LIDAR_SCAN", "laser") != nullptr);
  CHECK(only.mount()->x() == 0.04);

  LidarMount two(std::nullopt, "TF_STATIC");
  two.addStatic(transform("base_link", "front_laser", 0.3));
  two.addStatic(transform("base_link", "rear_laser", -0.3));
  CHECK(two.forScan(bus, "LIDAR_SCAN", "laser") == nullptr);
  REQUIRE(two.forScan(bus, "LIDAR_SCAN", "rear_laser") != nullptr);
  CHECK(two.mount()->x() == -0.3);
}

TEST_CASE("a mount in the config wins over TF_STATIC, and a disagreeing TF_STATIC is recorded") {
  bus::MemoryBus bus;
  LidarMount agree(Pose2(0.04, 0.0, 0.0), "TF_STATIC");
  agree.addStatic(transform("base_link", "laser", 0.0405));  // within 1 mm
  CHECK(agree.forScan(bus, "LIDAR_SCAN", "laser")->x() == 0.04);
  CHECK(!agree.disagreeingStatic());
  CHECK(agree.source() == "process.lidar_mount_xyyaw");

  LidarMount disagree(Pose2(0.04, 0.0, 0.0), "TF_STATIC");
  CHECK(disagree.forScan(bus, "LIDAR_SCAN", "laser")->x() == 0.04);  // no TF_STATIC: the config's
  disagree.addStatic(transform("base_link", "laser", 0.22));
  CHECK(disagree.forScan(bus, "LIDAR_SCAN", "laser")->x() == 0.04);  // TF_STATIC disagrees: still the config's
  REQUIRE(disagree.disagreeingStatic());
  CHECK(disagree.disagreeingStatic()->x() == 0.22);
  CHECK(disagree.reportAtEnd("LIDAR_SCAN"));
  CHECK(dropped(bus) == 0);
}

TEST_CASE("with no mount anywhere every scan is dropped and the end of the run reports a failure") {
  bus::MemoryBus bus;
  LidarMount mount(std::nullopt, "TF_STATIC");
  CHECK(mount.reportAtEnd("LIDAR_SCAN"));  // no scan came: nothing lost
  const double nan = std::numeric_limits<double>::quiet_NaN();
  mount.addStatic(transform("base_link", "laser", nan));  // not finite: ignored
  for (int i = 0; i < 3; ++i) CHECK(mount.forScan(bus, "LIDAR_SCAN", "laser") == nullptr);
  CHECK(mount.scansWithoutMount() == 3);
  CHECK(dropped(bus) == 3);
  CHECK(!mount.reportAtEnd("LIDAR_SCAN"));
}

TEST_CASE("mounts differ beyond 1 mm or 1 mrad, across the angle wrap too") {
  CHECK(!mountsDiffer(Pose2(0.1, 0.0, 0.0), Pose2(0.1005, 0.0, 0.0)));
  CHECK(mountsDiffer(Pose2(0.1, 0.0, 0.0), Pose2(0.102, 0.0, 0.0)));
  CHECK(mountsDiffer(Pose2(0.0, 0.0, 0.0), Pose2(0.0, 0.0, 0.002)));
  CHECK(!mountsDiffer(Pose2(0.0, 0.0, M_PI - 1e-4), Pose2(0.0, 0.0, -M_PI + 1e-4)));
}

}  // namespace
}  // namespace cairn::mapper
