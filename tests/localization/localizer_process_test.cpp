// cairn-localizer as a process: offline over a simulated log (tracking, global
// localization, determinism), over a log with bad input (initial poses NaN and off the
// map, scans without valid beams), with a map that does not load, and live over LCM
// next to cairn-sim.

#include <unistd.h>

#include <csignal>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "bus/msg_conversion.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/localization_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"
#include "testing/read_file.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

std::string tempPath(const std::string& name) { return testing::tempPath("localizer_test", name); }

int runChild(const std::vector<std::string>& argv) {
  return testing::runToEnd(argv, tempPath("children.txt"), 120s);
}

template <class Msg> std::vector<Msg> messages(const std::string& log, const std::string& channel) {
  return testing::logMessages<Msg>(log, channel);
}

std::string bin(const std::string& name) { return testing::binDir() + "/cairn-" + name; }

// The simulated log and the world's map, made once for every test case.
struct SimData {
  std::string log = tempPath("sim.lcmlog");
  std::string map = tempPath("world.yaml");
  SimData() {
    REQUIRE(runChild({bin("sim"), "--config", "configs/sim.yaml", "--duration", "60", "-o", log}) == 0);
    REQUIRE(runChild({bin("map-export"), "--sim-config", "configs/sim.yaml", "-o", map}) == 0);
  }
};
const SimData& simData() {
  static const SimData data;
  return data;
}

// A config over configs/localizer/sim.yaml with the test's map and these extra lines.
std::string config(const std::string& name, const std::string& map_file, const std::string& extra) {
  const std::string path = tempPath(name + ".yaml");
  std::ofstream(path) << "extends: " << testing::sourceDir() << "/configs/localizer/sim.yaml\n"
                      << extra << "\nprocess:\n  map_file: " << map_file << "\n"
                      << "  lidar_mount_xyyaw: [0.1, 0.0, 0.0]\n";
  return path;
}

// Position error of each pose against the ground truth at the nearest earlier stamp.
std::vector<double> errors(const std::vector<cairn::pose2_stamped_t>& poses,
                           const std::vector<cairn::pose2_stamped_t>& truth) {
  std::vector<double> out;
  size_t j = 0;
  for (const auto& p : poses) {
    while (j + 1 < truth.size() && truth[j + 1].utime <= p.utime) ++j;
    out.push_back(std::hypot(p.x_m - truth[j].x_m, p.y_m - truth[j].y_m));
  }
  return out;
}

}  // namespace

TEST_CASE("cairn-localizer offline tracks the simulated robot from a configured pose, deterministically") {
  const SimData& sim = simData();
  const std::string cfg = config("pose", sim.map, "amcl: {seed: 3}");
  std::ofstream(cfg, std::ios::app) << "  start: pose\n  initial_pose_xyyaw: [5.2, 4.9, 0.1]\n";
  const std::string a = tempPath("a.lcmlog"), b = tempPath("b.lcmlog");
  REQUIRE(runChild({bin("localizer"), "--config", cfg, "--offline", sim.log, "-o", a}) == 0);
  REQUIRE(runChild({bin("localizer"), "--config", cfg, "--offline", sim.log, "-o", b}) == 0);
  CHECK(testing::readFileBytes(a) == testing::readFileBytes(b));
  const auto poses = messages<cairn::pose2_stamped_t>(a, "POSE_LOCALIZED");
  CHECK(poses.size() >= 595);  // one per scan: 10 Hz for 60 s
  const auto e = errors(poses, messages<cairn::pose2_stamped_t>(sim.log, "GROUND_TRUTH"));
  double worst_after_5s = 0.0;
  for (size_t i = 50; i < e.size(); ++i) worst_after_5s = std::max(worst_after_5s, e[i]);
  CHECK(worst_after_5s < 0.15);
  CHECK(poses.back().covariance[0] > 0.0);
  CHECK(poses.back().covariance[0] < 0.05);
  const auto corrections = messages<cairn::pose2_stamped_t>(a, "TF_MAP_ODOM");
  REQUIRE(!corrections.empty());
  CHECK(corrections.back().child_frame_id == "odom");
  // The sim's odometry starts at its initial pose (5, 5, 0): that is map->odom.
  CHECK(std::hypot(corrections.back().x_m - 5.0, corrections.back().y_m - 5.0) < 0.15);
  const auto status = messages<cairn::localization_status_t>(a, "LOCALIZATION_STATUS");
  REQUIRE(!status.empty());
  CHECK(status.back().state == "tracking");
  CHECK_FALSE(status.back().lost);
  CHECK(status.back().num_particles >= 500);
  CHECK(status.back().num_particles <= 5000);
  CHECK(status.back().num_updates < status.back().num_scans);
}

TEST_CASE("cairn-localizer offline finds the robot with no initial pose by scan-to-map branch and bound") {
  // AMCL's global localization on this corridor world is measured in bench/localization.
  const SimData& sim = simData();
  const auto truth = messages<cairn::pose2_stamped_t>(sim.log, "GROUND_TRUTH");
  const std::string out = tempPath("global.lcmlog");
  const std::string cfg = config("global", sim.map, "algorithm: scan_to_map");
  REQUIRE(runChild({bin("localizer"), "--config", cfg, "--offline", sim.log, "-o", out}) == 0);
  const auto e = errors(messages<cairn::pose2_stamped_t>(out, "POSE_LOCALIZED"), truth);
  REQUIRE(e.size() > 590);
  CHECK(e.front() < 0.2);  // found from the first scan
  CHECK(*std::max_element(e.begin(), e.end()) < 0.2);
  const auto status = messages<cairn::localization_status_t>(out, "LOCALIZATION_STATUS");
  REQUIRE(!status.empty());
  CHECK(status.back().algorithm == "scan_to_map");
  CHECK(status.back().state == "tracking");
  CHECK(status.back().score > 0.4);
}

TEST_CASE("cairn-localizer rejects bad initial poses and beamless scans, keeping the last pose as stale") {
  const SimData& sim = simData();
  const std::string algorithm = GENERATE(std::string("amcl"), std::string("scan_to_map"));
  INFO(algorithm);
  // The sim log with INITIAL_POSE NaN at 2 s, off the map at 3 s, good at 4 s, and no
  // valid beam in any scan from 20 s to 22 s.
  const std::string bad = tempPath("bad.lcmlog");
  {
    bus::LogReader reader(sim.log);
    bus::LogWriter writer(bad);
    Utime t0 = 0;
    int sent = 0;
    const auto initial = [&](Utime t, double x, double y) {
      std::vector<uint8_t> bytes;
      auto msg = bus::toStampedMsg(t, "map", "base_link", Pose2(x, y, 0.0));
      bytes.resize(static_cast<size_t>(msg.getEncodedSize()));
      msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      writer.write(t, "INITIAL_POSE", bytes.data(), bytes.size());
    };
    while (auto event = reader.next()) {
      if (t0 == 0) t0 = event->utime;
      const double t = utimeToSeconds(event->utime - t0);
      if (sent == 0 && t > 2.0) initial(event->utime, NAN, 5.0), ++sent;
      if (sent == 1 && t > 3.0) initial(event->utime, 500.0, 5.0), ++sent;
      if (sent == 2 && t > 4.0) initial(event->utime, 6.9, 5.0), ++sent;  // the robot is near (7, 5) then
      cairn::laser_scan_t scan;
      const int size = static_cast<int>(event->data.size());
      if (event->channel == "LIDAR_SCAN" && t > 20.0 && t < 22.0 && scan.decode(event->data.data(), 0, size) == size) {
        for (float& r : scan.ranges_m) r = NAN;
        std::vector<uint8_t> bytes(static_cast<size_t>(scan.getEncodedSize()));
        scan.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        writer.write(event->utime, event->channel, bytes.data(), bytes.size());
        continue;
      }
      writer.write(event->utime, event->channel, event->data.data(), event->data.size());
    }
  }
  const std::string out = tempPath("bad_out_" + algorithm + ".lcmlog");
  const std::string cfg = config("wait_" + algorithm, sim.map, "algorithm: " + algorithm);
  std::ofstream(cfg, std::ios::app) << "  start: wait\n";
  REQUIRE(runChild({bin("localizer"), "--config", cfg, "--offline", bad, "-o", out}) == 0);
  const auto status = messages<cairn::localization_status_t>(out, "LOCALIZATION_STATUS");
  REQUIRE(!status.empty());
  CHECK(status.front().state == "uninitialized");
  CHECK(status.back().algorithm == algorithm);
  CHECK(status.back().num_rejected_initial_poses == 1);  // off the map; the NaN one never gets past the bus
  CHECK(status.back().num_bad_scans >= 19);
  CHECK(status.back().num_bad_scans <= 21);
  CHECK(status.back().state == "tracking");
  bool saw_stale = false, saw_off_map = false;
  for (const auto& s : status) {
    saw_stale = saw_stale || s.stale;
    saw_off_map = saw_off_map || s.problem == "initial pose rejected: not in the map's free space";
  }
  CHECK(saw_stale);
  CHECK(saw_off_map);
  const auto poses = messages<cairn::pose2_stamped_t>(out, "POSE_LOCALIZED");
  REQUIRE(poses.size() > 500);  // from the good initial pose on, through the bad scans
  for (const auto& p : poses) REQUIRE(std::isfinite(p.x_m + p.y_m + p.yaw_rad));
  const auto e = errors(poses, messages<cairn::pose2_stamped_t>(sim.log, "GROUND_TRUTH"));
  CHECK(*std::max_element(e.end() - 100, e.end()) < 0.15);
  const auto heartbeat = messages<cairn::process_status_t>(out, "STATUS_LOCALIZER");
  REQUIRE(!heartbeat.empty());
  int64_t dropped = 0, non_finite = 0;
  for (const auto& c : heartbeat.back().channels) {
    if (c.channel == "INITIAL_POSE") dropped = c.dropped, non_finite = c.rejected_non_finite;
  }
  CHECK(dropped == 1);
  CHECK(non_finite == 1);
}

TEST_CASE("cairn-localizer with a map that does not load stops with exit code 2, naming the file and why") {
  const SimData& sim = simData();
  // Absent, an image cut short, YAML that is not a map, and a state cut short.
  std::ofstream(tempPath("short.pgm"), std::ios::binary) << "P5\n200 200\n255\n" << std::string(1000, '\xfe');
  std::ofstream(tempPath("short.yaml")) << "image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  std::ofstream(tempPath("garbage.yaml")) << "[this is: not, a map\n";
  std::ofstream(tempPath("cut.yaml"), std::ios::binary) << std::string("\x93\xaf" "CAIRN_MAP_STATE" "\x04", 18);
  const std::string map = GENERATE(std::string("absent_map"), std::string("short"), std::string("garbage"),
                                   std::string("cut"));
  INFO(map);
  const std::string out = tempPath("nomap_" + map + ".lcmlog");
  const std::string output = tempPath("nomap_" + map + ".txt");
  const std::string cfg = config("nomap_" + map, tempPath(map + ".yaml"), "");
  CHECK(testing::runToEnd({bin("localizer"), "--config", cfg, "--offline", sim.log, "-o", out}, output, 120s) == 2);
  std::ifstream in(output);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  INFO(text);
  CHECK(text.find(cfg + ": process.map_file: ") != std::string::npos);
  CHECK(text.find(map == "short" ? "short.pgm" : map + ".yaml") != std::string::npos);
  CHECK((!std::filesystem::exists(out) || messages<cairn::pose2_stamped_t>(out, "POSE_LOCALIZED").empty()));
}

TEST_CASE("cairn-localizer live next to cairn-sim: localized poses over LCM, INITIAL_POSE NaN rejected") {
  const SimData& sim = simData();
  bus::LcmBus lcm("udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 23) % 20000) + "?ttl=0");
  cairn::pose2_stamped_t truth{}, localized{};
  cairn::localization_status_t status{};
  int poses = 0;
  double worst = 0.0;
  lcm.subscribe<cairn::pose2_stamped_t>("GROUND_TRUTH", [&](const auto& msg) { truth = msg; });
  lcm.subscribe<cairn::localization_status_t>("LOCALIZATION_STATUS", [&](const auto& msg) { status = msg; });
  lcm.subscribe<cairn::pose2_stamped_t>("POSE_LOCALIZED", [&](const auto& msg) {
    localized = msg;
    if (++poses > 30 && truth.utime != 0) worst = std::max(worst, std::hypot(msg.x_m - truth.x_m, msg.y_m - truth.y_m));
  });
  const std::string cfg = config("live", sim.map, "");
  std::ofstream(cfg, std::ios::app) << "  start: pose\n  initial_pose_xyyaw: [5.0, 5.0, 0.0]\n";
  const std::string log = tempPath("children.txt");
  testing::ChildProcess localizer({bin("localizer"), "--config", cfg, "--lcm-url", lcm.url()}, log);
  REQUIRE(testing::waitUntil([&] { return status.utime != 0; }, [&] { lcm.handle(10); }, 10s));
  testing::ChildProcess simulator({bin("sim"), "--config", "configs/sim.yaml", "--lcm-url", lcm.url(), "--speed", "2"}, log);
  REQUIRE(testing::waitUntil([&] { return poses >= 80; }, [&] { lcm.handle(10); }, 20s));
  CHECK(worst < 0.25);  // live: the truth read may lag the pose by a message
  CHECK(status.state == "tracking");
  int64_t non_finite = 0;
  lcm.subscribe<cairn::process_status_t>("STATUS_LOCALIZER", [&](const auto& msg) {
    for (const auto& c : msg.channels) {
      if (c.channel == "INITIAL_POSE") non_finite = c.rejected_non_finite;
    }
  });
  lcm.publish("INITIAL_POSE", bus::toStampedMsg(wallUtime(), "map", "base_link", Pose2(NAN, 0.0, 0.0)));
  REQUIRE(testing::waitUntil([&] { return non_finite == 1; }, [&] { lcm.handle(10); }, 5s));
  CHECK(status.num_rejected_initial_poses == 0);
  CHECK(status.state == "tracking");
  simulator.signal(SIGTERM);
  localizer.signal(SIGTERM);
  CHECK(localizer.waitFor(10s) == 0);
}

}  // namespace cairn
