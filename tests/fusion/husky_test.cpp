// cairn-fusion over robot_localization's Husky bag (CAIRN_DATA_DIR, README section 5):
// with the IMU mount of robot_localization's test applied, the final x, y of the EKF and
// UKF fall within robot_localization's own regression tolerance of its EKF/UKF results;
// the mount's yaw taken from TF_STATIC gives the same path as the configured one.
// Exits 77 (ctest skip) when the bag is absent.

#define CATCH_CONFIG_RUNNER
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bus/log_file.h"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "support/process.h"
#include "testing/catch.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
const fs::path kBag = fs::path(CAIRN_DATA_DIR) / "robot-localization-bags/test1.bag";

std::string tempPath(const std::string& name) { return cairn::testing::tempPath("fusion_husky", name); }

int runChild(const std::vector<std::string>& argv) {
  return cairn::testing::runToEnd(argv, tempPath("children.txt"), 120s);
}

const std::string& importedLog() {
  static const std::string log = [] {
    const std::string out = tempPath("bag.lcmlog");
    REQUIRE(runChild({cairn::testing::binDir() + "/cairn-import", kBag.string(), "-o", out}) == 0);
    return out;
  }();
  return log;
}

std::vector<cairn::pose2_stamped_t> fusedPoses(const std::string& config, const std::string& input) {
  const std::string out = tempPath("fused.lcmlog");
  REQUIRE(runChild({cairn::testing::binDir() + "/cairn-fusion", "--config", config, "--offline", input, "-o", out}) == 0);
  std::vector<cairn::pose2_stamped_t> poses;
  cairn::bus::LogReader reader(out);
  while (auto event = reader.next()) {
    cairn::pose2_stamped_t msg;
    if (event->channel == "POSE_ODOM" && msg.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0) {
      poses.push_back(msg);
    }
  }
  fs::remove(out);
  return poses;
}

// robot_localization's targets and tolerances (its test yaml files, 3D distance; ours is 2D).
void checkFinal(const std::string& config, double x, double y, double tolerance) {
  INFO(config);
  const auto poses = fusedPoses(config, importedLog());
  REQUIRE(poses.size() > 10000);
  const double d = std::hypot(poses.back().x_m - x, poses.back().y_m - y);
  INFO("final " << poses.back().x_m << ", " << poses.back().y_m << ": " << d << " m from robot_localization");
  CHECK(d < tolerance);
}

}  // namespace

TEST_CASE("the EKF ends within robot_localization's tolerance of its EKF result") {
  checkFinal("configs/fusion/husky.yaml", -40.0454, -76.9988, 1.0452);
}

TEST_CASE("the UKF ends within robot_localization's tolerance of its UKF result") {
  checkFinal("configs/fusion/husky_ukf.yaml", -39.7333, -76.9820, 1.2910);
}

TEST_CASE("the IMU mount's yaw from TF_STATIC gives the same path as the configured mount") {
  const std::string with_tf = tempPath("with_tf.lcmlog");
  {
    cairn::bus::LogReader reader(importedLog());
    cairn::bus::LogWriter writer(with_tf);
    bool written = false;
    while (auto event = reader.next()) {
      if (!written) {
        cairn::static_transform_t mount{};
        mount.utime = event->utime;
        mount.frame_id = "base_link";
        mount.child_frame_id = "imu_link";
        mount.x_m = 0.0;
        mount.y_m = -0.3;
        mount.yaw_rad = -1.570796327;
        std::vector<uint8_t> data(static_cast<size_t>(mount.getEncodedSize()));
        mount.encode(data.data(), 0, static_cast<int>(data.size()));
        writer.write(event->utime, "TF_STATIC", data.data(), data.size());
        written = true;
      }
      writer.write(event->utime, event->channel, event->data.data(), event->data.size());
    }
  }
  const auto configured = fusedPoses("configs/fusion/husky.yaml", importedLog());
  const auto from_tf = fusedPoses("tests/fusion/husky_mount_yaw_from_tf.yaml", with_tf);
  const auto roll_only = fusedPoses("tests/fusion/husky_mount_yaw_from_tf.yaml", importedLog());
  REQUIRE(!configured.empty());
  REQUIRE(from_tf.size() == configured.size());
  REQUIRE(!roll_only.empty());
  const auto distance = [](const cairn::pose2_stamped_t& a, const cairn::pose2_stamped_t& b) {
    return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
  };
  CHECK(distance(from_tf.back(), configured.back()) < 1e-6);
  // Without the TF_STATIC message the yaw is missing and the path goes elsewhere.
  CHECK(distance(roll_only.back(), configured.back()) > 10.0);
  fs::remove(with_tf);
}

int main(int argc, char** argv) {
  if (!fs::exists(kBag)) {
    std::printf("skip: %s not found\n", kBag.c_str());
    return 77;
  }
  const int result = Catch::Session().run(argc, argv);
  fs::remove(tempPath("bag.lcmlog"));
  fs::remove(tempPath("children.txt"));
  return result;
}
