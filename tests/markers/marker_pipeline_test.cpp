// The marker pipeline as processes over logs: cairn-camera-sim renders a drive over the
// field, cairn-marker-detector finds the markers, cairn-localizer (ArUco mode, markers only) publishes
// POSE_LOCALIZED near the simulator's truth, deterministically; corrupt images are
// counted and never make the pose jump.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include <csignal>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "cairn/camera_markers_t.hpp"
#include "cairn/image_t.hpp"
#include "cairn/marker_localizer_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"
#include "testing/read_file.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

std::string tempPath(const std::string& name) { return testing::tempPath("markers_test", name); }

int runChild(const std::vector<std::string>& argv) {
  return testing::runToEnd(argv, tempPath("children.txt"), 60s);
}

template <class Msg> std::vector<Msg> messages(const std::string& log, const std::string& channel) {
  return testing::logMessages<Msg>(log, channel);
}

std::string bin(const std::string& name) { return testing::binDir() + "/" + name; }

// Errors of POSE_LOCALIZED against GROUND_TRUTH at the same image time: position (m) and yaw (rad).
std::vector<std::pair<double, double>> errors(const std::string& sim_log, const std::string& pose_log) {
  std::map<int64_t, cairn::pose2_stamped_t> truth;
  for (const auto& t : messages<cairn::pose2_stamped_t>(sim_log, "GROUND_TRUTH")) truth[t.utime] = t;
  std::vector<std::pair<double, double>> out;
  for (const auto& p : messages<cairn::pose2_stamped_t>(pose_log, "POSE_LOCALIZED")) {
    const auto it = truth.find(p.utime);
    REQUIRE(it != truth.end());
    const double yaw = std::remainder(p.yaw_rad - it->second.yaw_rad, 2.0 * M_PI);
    out.emplace_back(std::hypot(p.x_m - it->second.x_m, p.y_m - it->second.y_m), std::abs(yaw));
  }
  return out;
}

}  // namespace

TEST_CASE("markers: simulated camera -> detector -> localizer follows the truth, deterministically") {
  const std::string sim = tempPath("sim.lcmlog"), det = tempPath("det.lcmlog"), a = tempPath("a.lcmlog"),
                    b = tempPath("b.lcmlog");
  REQUIRE(runChild({bin("cairn-camera-sim"), "--config", "configs/markers/camera_sim.yaml", "--duration", "6", "-o", sim}) == 0);
  REQUIRE(runChild({bin("cairn-marker-detector"), "--config", "configs/markers/detector.yaml", "--offline", sim, "-o", det}) == 0);
  REQUIRE(runChild({bin("cairn-localizer"), "--config", "configs/localizer/aruco_markers_only.yaml", "--offline", det, "-o", a}) == 0);
  REQUIRE(runChild({bin("cairn-localizer"), "--config", "configs/localizer/aruco_markers_only.yaml", "--offline", det, "-o", b}) == 0);
  CHECK(testing::readFileBytes(a) == testing::readFileBytes(b));

  const auto frames = messages<cairn::camera_markers_t>(det, "CAMERA_MARKERS");
  CHECK(frames.size() == 60);
  const auto errs = errors(sim, a);
  CHECK(errs.size() > 45);
  double sum_position = 0.0, max_yaw = 0.0;
  for (const auto& [position, yaw] : errs) {
    sum_position += position;
    max_yaw = std::max(max_yaw, yaw);
  }
  CHECK(sum_position / static_cast<double>(errs.size()) < 0.003);
  CHECK(max_yaw < 0.05);
  const auto status = messages<cairn::marker_localizer_status_t>(a, "MARKER_LOCALIZER_STATUS");
  REQUIRE(!status.empty());
  CHECK(status.back().method == "planar");
  CHECK(status.back().frames == 60);
  CHECK(status.back().poses_published == static_cast<int64_t>(errs.size()));
  for (const std::string& path : {sim, det, a, b, tempPath("children.txt")}) std::filesystem::remove(path);
}

TEST_CASE("markers: corrupt and wrong-size images are counted and the pose does not jump") {
  const std::string sim = tempPath("sim2.lcmlog"), bad = tempPath("bad.lcmlog"), det = tempPath("det2.lcmlog"),
                    out = tempPath("out2.lcmlog");
  REQUIRE(runChild({bin("cairn-camera-sim"), "--config", "configs/markers/camera_sim.yaml", "--duration", "4", "-o", sim}) == 0);
  {
    bus::LogReader reader(sim);
    bus::LogWriter writer(bad);
    int n = 0;
    while (auto event = reader.next()) {
      cairn::image_t image;
      if (event->channel == "CAMERA_IMAGE" && image.decode(event->data.data(), 0, static_cast<int>(event->data.size())) > 0) {
        ++n;
        if (n % 5 == 0) image.data.resize(image.data.size() / 3);  // truncated PNG
        if (n % 7 == 0) image.width_px = 320;                      // does not match the data
        image.size_bytes = static_cast<int32_t>(image.data.size());
        std::vector<uint8_t> bytes(static_cast<size_t>(image.getEncodedSize()));
        image.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        writer.write(event->utime, event->channel, bytes.data(), bytes.size());
      } else {
        writer.write(event->utime, event->channel, event->data.data(), event->data.size());
      }
    }
  }
  REQUIRE(runChild({bin("cairn-marker-detector"), "--config", "configs/markers/detector.yaml", "--offline", bad, "-o", det}) == 0);
  REQUIRE(runChild({bin("cairn-localizer"), "--config", "configs/localizer/aruco_markers_only.yaml", "--offline", det, "-o", out}) == 0);
  int corrupt = 0;
  for (const auto& frame : messages<cairn::camera_markers_t>(det, "CAMERA_MARKERS")) corrupt += frame.status == "corrupt_image";
  // 40 frames: every 5th truncated (8), every 7th resized (5, one of them also truncated).
  CHECK(corrupt == 12);
  for (const auto& [position, yaw] : errors(sim, out)) {
    CHECK(position < 0.02);
    CHECK(yaw < 0.05);
  }
  for (const std::string& path : {sim, bad, det, out, tempPath("children.txt")}) std::filesystem::remove(path);
}

TEST_CASE("markers: the three processes live over LCM give poses near the truth") {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 31) % 20000) + "?ttl=0";
  bus::LcmBus bus(url);
  std::map<int64_t, cairn::pose2_stamped_t> truth;
  std::vector<cairn::pose2_stamped_t> poses;
  bus.subscribe<cairn::pose2_stamped_t>("GROUND_TRUTH", [&](const auto& msg) { truth[msg.utime] = msg; });
  bus.subscribe<cairn::pose2_stamped_t>("POSE_LOCALIZED", [&](const auto& msg) { poses.push_back(msg); });
  const std::string log = tempPath("live.txt");
  testing::ChildProcess localizer({bin("cairn-localizer"), "--config", "configs/localizer/aruco_markers_only.yaml", "--lcm-url", url}, log);
  testing::ChildProcess detector({bin("cairn-marker-detector"), "--config", "configs/markers/detector.yaml", "--lcm-url", url}, log);
  testing::ChildProcess camera({bin("cairn-camera-sim"), "--config", "configs/markers/camera_sim.yaml", "--lcm-url", url}, log);
  REQUIRE(testing::waitUntil([&] { return poses.size() >= 10; }, [&] { bus.handle(20); }, 20s));
  int compared = 0;
  for (const auto& p : poses) {
    const auto it = truth.find(p.utime);
    if (it == truth.end()) continue;
    ++compared;
    CHECK(std::hypot(p.x_m - it->second.x_m, p.y_m - it->second.y_m) < 0.02);
  }
  CHECK(compared >= 5);
  for (auto* child : {&camera, &detector, &localizer}) {
    child->signal(SIGINT);
    CHECK(child->waitFor(5s).value_or(-1) == 0);
  }
  std::filesystem::remove(log);
}

}  // namespace cairn
