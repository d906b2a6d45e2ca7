// cairn-mapper offline over a simulated log into which bad input was written: odometry
// 1e308 m away, NaN odometry, degenerate scans (one beam, no beam, every beam at one angle)
// and a far-future scan. It must map on as if they were not there, and count each.
// And with no lidar mount in its config, it takes the mount from TF_STATIC (as cairn-import
// writes it) or drops and counts the scans when there is none.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "bus/log_file.h"
#include "cairn/laser_scan_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/slam_status_t.hpp"
#include "cairn/static_transform_t.hpp"
#include "cairn/wheel_odometry_t.hpp"
#include "support/log_messages.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

template <class Msg> void put(bus::LogWriter& out, Utime t, const std::string& channel, const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  out.write(t, channel, bytes.data(), bytes.size());
}

laser_scan_t withBeams(laser_scan_t scan, Utime t, int n, float angle) {
  scan.utime = t;
  scan.num_beams = n;
  scan.ranges_m.assign(static_cast<size_t>(n), 2.0f);
  scan.angles_rad.assign(static_cast<size_t>(n), angle);
  scan.time_offset_s.assign(static_cast<size_t>(n), 0.0f);
  scan.intensities.assign(static_cast<size_t>(n), 0.0f);
  return scan;
}

// The clean log with the bad messages after its 30th scan.
void corrupt(const std::string& in, const std::string& out_path) {
  bus::LogReader reader(in);
  bus::LogWriter out(out_path);
  int scans = 0;
  while (auto event = reader.next()) {
    out.write(event->utime, event->channel, event->data.data(), event->data.size());
    if (event->channel != "LIDAR_SCAN" || ++scans != 30) continue;
    laser_scan_t scan;
    scan.decode(event->data.data(), 0, static_cast<int>(event->data.size()));
    const Utime t = event->utime;
    put(out, t + 1000, "LIDAR_SCAN", withBeams(scan, t + 1000, 1, 0.0f));
    put(out, t + 2000, "LIDAR_SCAN", withBeams(scan, t + 2000, 0, 0.0f));
    put(out, t + 3000, "LIDAR_SCAN", withBeams(scan, t + 3000, 360, 0.3f));
    laser_scan_t future = scan;
    future.utime = t + 4'000'000'000'000'000;
    put(out, t + 4000, "LIDAR_SCAN", future);
    wheel_odometry_t odom{};
    odom.utime = t + 1500;
    odom.x_m = 1e308;
    odom.y_m = -1e308;
    put(out, odom.utime, "ODOM_WHEEL", odom);
    odom.utime = t + 1600;
    odom.x_m = 1e30;
    odom.y_m = 0.0;
    put(out, odom.utime, "ODOM_WHEEL", odom);
    odom.utime = t + 1700;
    odom.x_m = std::numeric_limits<double>::quiet_NaN();
    put(out, odom.utime, "ODOM_WHEEL", odom);
  }
}

const cairn::channel_status_t* channel(const cairn::process_status_t& status, const std::string& name) {
  for (const auto& c : status.channels) {
    if (c.channel == name) return &c;
  }
  return nullptr;
}

// `in` with T_base_link_laser = (x, 0, 0) on TF_STATIC first, as cairn-import writes it.
void withMount(const std::string& in, const std::string& out_path, double x) {
  bus::LogReader reader(in);
  bus::LogWriter out(out_path);
  bool first = true;
  while (auto event = reader.next()) {
    if (first) {
      static_transform_t mount{};
      mount.utime = event->utime;
      mount.frame_id = "base_link";
      mount.child_frame_id = "laser";
      mount.x_m = x;
      put(out, event->utime, "TF_STATIC", mount);
      first = false;
    }
    out.write(event->utime, event->channel, event->data.data(), event->data.size());
  }
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("cairn-mapper without a mount in its config takes it from TF_STATIC, or drops and counts the scans") {
  const std::string dir = testing::tempPath("mapper_tf_static", "dir");
  std::filesystem::create_directories(dir);
  const std::string sim = dir + "/sim.lcmlog", mounted = dir + "/mounted.lcmlog", config = dir + "/no_mount.yaml";
  const std::string wrong = dir + "/wrong.lcmlog";
  const auto bin = [](const std::string& name) { return testing::binDir() + "/cairn-" + name; };
  REQUIRE(testing::runToEnd({bin("sim"), "--config", "configs/sim.yaml", "--duration", "15", "-o", sim}, dir + "/log.txt", 60s) == 0);
  withMount(sim, mounted, 0.1);  // cairn-sim's mount, as configs/mapper/sim.yaml declares it
  withMount(sim, wrong, 0.3);    // a TF_STATIC the config's mount overrides
  std::ofstream(config) << "extends: " << std::filesystem::absolute("configs/mapper/sim.yaml").string()
                        << "\nprocess: {lidar_mount_xyyaw: []}\n";
  const auto map = [&](const std::string& cfg, const std::string& in, const std::string& name) {
    return testing::runToEnd({bin("mapper"), "--config", cfg, "--offline", in, "-o", dir + "/" + name + ".lcmlog",
                              "--trajectory-out", dir + "/" + name + ".tum", "--trajectory-frame", "lidar"},
                             dir + "/" + name + ".txt", 120s);
  };
  REQUIRE(map("configs/mapper/sim.yaml", sim, "configured") == 0);
  REQUIRE(map(config, mounted, "from_tf_static") == 0);
  REQUIRE(map("configs/mapper/sim.yaml", wrong, "overridden") == 0);
  CHECK(map(config, sim, "no_mount") == 1);  // a log that maps nothing is a failed run
  const std::string configured = readAll(dir + "/configured.tum");
  CHECK(!configured.empty());
  CHECK(readAll(dir + "/from_tf_static.tum") == configured);  // the same mount, pose for pose
  CHECK(readAll(dir + "/overridden.tum") == configured);      // the config's mount wins over TF_STATIC's
  CHECK(readAll(dir + "/overridden.txt").find("is not TF_STATIC's base_link -> laser") != std::string::npos);
  CHECK(readAll(dir + "/no_mount.txt").find("no lidar mount: all") != std::string::npos);

  const auto status = testing::logMessages<cairn::process_status_t>(dir + "/no_mount.lcmlog", "STATUS_MAPPER");
  REQUIRE(!status.empty());
  const auto* scan = channel(status.back(), "LIDAR_SCAN");
  REQUIRE(scan);
  CHECK(scan->received > 0);
  CHECK(scan->dropped == scan->received);
  CHECK(testing::logMessages<cairn::slam_status_t>(dir + "/no_mount.lcmlog", "SLAM_STATUS").back().num_nodes == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("cairn-mapper maps on through absurd odometry, degenerate scans and a far-future stamp, and counts them") {
  const std::string dir = testing::tempPath("mapper_bad_input", "dir");
  std::filesystem::create_directories(dir);
  const std::string sim = dir + "/sim.lcmlog", bad = dir + "/bad.lcmlog";
  const auto bin = [](const std::string& name) { return testing::binDir() + "/cairn-" + name; };
  REQUIRE(testing::runToEnd({bin("sim"), "--config", "configs/sim.yaml", "--duration", "30", "-o", sim}, dir + "/log.txt", 60s) == 0);
  corrupt(sim, bad);
  for (const std::string& in : {sim, bad}) {
    REQUIRE(testing::runToEnd({bin("mapper"), "--config", "configs/mapper/sim.yaml", "--offline", in, "-o", in + ".out"},
                              dir + "/log.txt", 120s) == 0);
  }
  const auto clean = testing::logMessages<cairn::slam_status_t>(sim + ".out", "SLAM_STATUS");
  const auto dirty = testing::logMessages<cairn::slam_status_t>(bad + ".out", "SLAM_STATUS");
  REQUIRE(!clean.empty());
  REQUIRE(!dirty.empty());
  INFO("nodes: clean " << clean.back().num_nodes << ", with bad input " << dirty.back().num_nodes);
  CHECK(dirty.back().num_nodes >= clean.back().num_nodes * 9 / 10);
  const auto status = testing::logMessages<cairn::process_status_t>(bad + ".out", "STATUS_MAPPER");
  REQUIRE(!status.empty());
  const auto* odom = channel(status.back(), "ODOM_WHEEL");
  const auto* scan = channel(status.back(), "LIDAR_SCAN");
  REQUIRE(odom);
  REQUIRE(scan);
  CHECK(odom->dropped == 2);  // 1e308 and 1e30 m: faster than a robot moves
  CHECK(odom->rejected_non_finite == 1);
  CHECK(scan->rejected_stamp == 1);
  for (const auto& c : status.back().channels) {
    INFO(c.channel);
    CHECK(c.handler_errors == 0);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
