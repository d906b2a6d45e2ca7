#include "core/options_check.h"

#include <cmath>
#include <string>

#include "testing/catch.h"

namespace cairn::options {
namespace {

struct Mount {
  XyYaw lidar_mount_xyyaw{0.1, 0.0, 0.0};
  template <class V> void visit(V& v) { v("lidar_mount_xyyaw", lidar_mount_xyyaw); }
};

std::string loadError(const std::string& text) {
  try {
    loadString<Mount>(text, "mount.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("an [x, y, yaw] option reads as the Pose2 it names and writes back as a list") {
  const Mount mount = loadString<Mount>("lidar_mount_xyyaw: [0.25, -0.5, 1.5]\n");
  CHECK(mount.lidar_mount_xyyaw.x == 0.25);
  CHECK(mount.lidar_mount_xyyaw.y == -0.5);
  CHECK(mount.lidar_mount_xyyaw.yaw == 1.5);
  CHECK(mount.lidar_mount_xyyaw.pose().isApprox(Pose2(0.25, -0.5, 1.5), 1e-12));
  const Mount back = loadString<Mount>(toYaml(mount));
  CHECK(back.lidar_mount_xyyaw.pose().isApprox(mount.lidar_mount_xyyaw.pose(), 1e-12));
}

TEST_CASE("an [x, y, yaw] option that is not three finite numbers is refused with the key and the reason") {
  CHECK(loadError("lidar_mount_xyyaw: [0.1, 0.0]\n") ==
        "mount.yaml:1:20: lidar_mount_xyyaw: expected [x, y, yaw], a list of three numbers (m, m, rad)");
  CHECK(loadError("lidar_mount_xyyaw: 0.1\n").find("lidar_mount_xyyaw: expected [x, y, yaw]") != std::string::npos);
  CHECK(loadError("lidar_mount_xyyaw: [0.1, 0.0, .nan]\n").find("lidar_mount_xyyaw[2]: expected a finite number") !=
        std::string::npos);
  CHECK(loadError("lidar_mount_xyyaw: [0.1, north, 0.0]\n").find("lidar_mount_xyyaw[1]: expected a number, got 'north'") !=
        std::string::npos);
}

TEST_CASE("options built in code with a non-finite [x, y, yaw] get options::Error from the shared check") {
  Mount mount;
  mount.lidar_mount_xyyaw.x = std::nan("");
  CHECK_THROWS_MATCHES(check(mount, "mount"), Error,
                       Catch::Matchers::Message("mount: lidar_mount_xyyaw[0]: expected a finite number"));
}

}  // namespace
}  // namespace cairn::options
