// cairn-dashboard in a real browser: cairn-sim feeds it over real LCM, the test
// publishes a map and watches for the goal the page sends, and browser_check.mjs
// drives five Chromium pages through playwright-core.

#include <signal.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "bus/msg_conversion.h"
#include "cairn/goal_t.hpp"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/odometry_estimate_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

cairn::occupancy_grid_t grid(int changed_cell) {
  std::vector<int8_t> cells(200 * 150, -1);
  for (int x = 0; x < 200; ++x) cells[static_cast<size_t>(75 * 200 + x)] = 100;  // a wall across the middle
  if (changed_cell >= 0) cells[static_cast<size_t>(changed_cell)] = 100;
  cairn::occupancy_grid_t msg{};
  msg.frame_id = "map";
  msg.resolution_m = 0.1f;
  msg.width = 200;
  msg.height = 150;
  msg.origin_x_m = 5.0;
  msg.origin_y_m = 5.0;
  msg.compression = 1;
  uLongf size = compressBound(cells.size());
  msg.data.resize(size);
  compress(msg.data.data(), &size, reinterpret_cast<const Bytef*>(cells.data()), cells.size());
  msg.data.resize(size);
  msg.num_bytes = static_cast<int32_t>(size);
  return msg;
}

template <class Msg> void writeEvent(bus::LogWriter& writer, Utime utime, const std::string& channel, const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  writer.write(utime, channel, bytes.data(), bytes.size());
}

// 20 s at 50 Hz: POSE_MAP along x at 1 m/s in "map", GROUND_TRUTH the same motion in a
// "world" frame 7 m away (as the simulator's is), so that only the alignment by the first
// pose puts them on top of each other.
void writePlaybackLog(const std::string& path) {
  bus::LogWriter writer(path);
  const Utime t0 = 1'700'000'000'000'000;
  for (int i = 0; i <= 1000; ++i) {
    const Utime t = t0 + 20'000 * i;
    writeEvent(writer, t, "POSE_MAP", bus::toStampedMsg(t, "map", "base_link", Pose2(0.02 * i, 1.0, 0.0)));
    writeEvent(writer, t, "GROUND_TRUTH", bus::toStampedMsg(t, "world", "base_link", Pose2(7.0 + 0.02 * i, 1.0, 0.0)));
  }
  writer.flush();
}

}  // namespace

TEST_CASE("browser: five browsers watch the simulator through the dashboard and send a goal") {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 11) % 20000) + "?ttl=0";
  const int port = 30000 + getpid() % 20000;
  const std::string log = "/tmp/cairn_dashboard_test_" + std::to_string(getpid()) + ".txt";
  bus::LcmBus bus(url);
  bool goal = false;
  bus.subscribe<cairn::goal_t>("GOAL", [&](const cairn::goal_t& msg) { goal = std::isfinite(msg.x_m) && std::isfinite(msg.y_m); });

  // The simulator and the dashboard run under procman, so the page's process buttons act.
  const std::string source = testing::sourceDir();
  const std::string deployment = "/tmp/cairn_dashboard_test_" + std::to_string(getpid()) + ".yaml";
  const std::string token = "browser-test-token";
  const std::string common = "env: ['LCM_DEFAULT_URL=" + url + "', 'CAIRN_DASHBOARD_TOKEN=" + token + "'], working_directory: " + source +
                             ", auto_start: true, restart: on_failure, depends_on: [], stop_timeout_s: 3.0}\n";
  std::ofstream(deployment) << "name: dashboard_test\nhosts: [local]\ncommands:\n"
                            << "  - {name: sim, host: local, group: sim, exec: '" << testing::binDir()
                            << "/cairn-sim --config configs/sim.yaml', " << common
                            << "  - {name: dashboard, host: local, group: ui, exec: '" << testing::binDir()
                            << "/cairn-dashboard --config configs/dashboard.yaml --port " << port << "', " << common;
  testing::ChildProcess procman({testing::binDir() + "/cairn-procman", "up", deployment, "--lcm-url", url, "--no-stdin",
                                 "--log-dir", "/tmp/cairn_dashboard_test_logs"}, log);
  // A map published as a mapper would, a few times a second; unchanged tiles are not resent.
  int changed_cell = -1;
  const auto pump = [&] {
    bus.publish("MAP", grid(changed_cell));
    bus.handle(200);
  };
  setenv("PLAYWRIGHT_CORE", (source + "/processes/dashboard/web/node_modules/playwright-core").c_str(), 1);
  testing::ChildProcess browser({"node", source + "/tests/dashboard/browser_check.mjs",
                                 "http://127.0.0.1:" + std::to_string(port) + "/?token=" + token,
                                 testing::binDir() + "/../dashboard.png"}, log);
  // Once the page has sent its goal, change one cell of tile (2, 1).
  REQUIRE(testing::waitUntil([&] { return goal || browser.poll().has_value(); }, pump, 60s));
  CHECK(goal);
  changed_cell = 100 * 200 + 150;
  REQUIRE(testing::waitUntil([&] { return browser.poll().has_value(); }, pump, 60s));
  CHECK(*browser.poll() == 0);
  CHECK_FALSE(procman.poll().has_value());
  procman.signal(SIGINT);
  CHECK(procman.waitFor(15s).value_or(-1) == 0);
  std::remove(deployment.c_str());
  if (*browser.poll() != 0) FAIL("browser check failed; see " << log);
}

TEST_CASE("browser: layers, a plot, the record button after a reload, a goal with a heading, its refusal, playback") {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 13) % 20000) + "?ttl=0";
  const int port = 30000 + (getpid() + 3) % 20000;
  const std::string dir = testing::tempPath("dashboard_panels", "dir");
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/test.txt";
  const std::string playback_log = dir + "/playback.lcmlog";
  writePlaybackLog(playback_log);
  bus::LcmBus bus(url);
  std::optional<cairn::goal_t> goal;
  bus.subscribe<cairn::goal_t>("GOAL", [&](const cairn::goal_t& msg) { goal = msg; });
  double max_vx = 0.0, last_vx = -1.0;
  bus.subscribe<cairn::twist_command_t>("CMD_VEL", [&](const cairn::twist_command_t& msg) {
    max_vx = std::max(max_vx, msg.vx_mps);
    last_vx = msg.vx_mps;
  });

  const std::string source = testing::sourceDir();
  const std::string deployment = dir + "/deployment.yaml";
  const std::string token = "browser-test-token";
  const std::string common = "env: ['LCM_DEFAULT_URL=" + url + "', 'CAIRN_DASHBOARD_TOKEN=" + token + "'], working_directory: " + source +
                             ", auto_start: true, restart: on_failure, depends_on: [], stop_timeout_s: 3.0}\n";
  std::ofstream(deployment) << "name: dashboard_panels\nhosts: [local]\ncommands:\n"
                            << "  - {name: sim, host: local, group: sim, exec: '" << testing::binDir()
                            << "/cairn-sim --config configs/sim.yaml', " << common
                            << "  - {name: logger, host: local, group: logging, exec: '" << testing::binDir() << "/cairn-logger -q -f " << dir
                            << "/recorded.lcmlog', " << common
                            << "  - {name: dashboard, host: local, group: ui, exec: '" << testing::binDir()
                            << "/cairn-dashboard --config configs/dashboard.yaml --port " << port << "', " << common;
  testing::ChildProcess procman({testing::binDir() + "/cairn-procman", "up", deployment, "--lcm-url", url, "--no-stdin",
                                 "--log-dir", dir + "/logs"}, log);
  // The map, a fused estimate whose speed swings between 0.2 and 0.8 m/s, and a planner
  // that refuses every goal.
  const auto start = std::chrono::steady_clock::now();
  const auto pump = [&] {
    bus.publish("MAP", grid(-1));
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cairn::odometry_estimate_t odom{};
    odom.utime = static_cast<Utime>(1e6 * t) + 1;
    odom.frame_id = "odom";
    odom.child_frame_id = "base_link";
    odom.filter = "aukf";
    odom.vx_mps = 0.5 + 0.3 * std::sin(t);
    bus.publish("ODOM_ESTIMATE", odom);
    if (goal) {
      cairn::planner_status_t status{};
      status.utime = goal->utime + 1000;
      status.state = "rejected";
      status.reason = "the goal is inside an obstacle";
      status.plan_status = "goal_in_collision";
      status.goals_rejected = 1;
      bus.publish("PLANNER_STATUS", status);
    }
    bus.handle(200);
  };
  setenv("PLAYWRIGHT_CORE", (source + "/processes/dashboard/web/node_modules/playwright-core").c_str(), 1);
  const std::string shots = testing::binDir() + "/..";
  testing::ChildProcess browser({"node", source + "/tests/dashboard/browser_panels.mjs",
                                 "http://127.0.0.1:" + std::to_string(port) + "/?token=" + token, playback_log,
                                 shots + "/dashboard_live.png", shots + "/dashboard_playback.png"}, log);
  REQUIRE(testing::waitUntil([&] { return browser.poll().has_value(); }, pump, 120s));
  REQUIRE(goal);
  CHECK(goal->has_yaw);
  CHECK(std::abs(goal->yaw_rad) < 0.3);  // the page dragged to the right
  CHECK(max_vx > 0.1);   // the arrow key drove
  CHECK(last_vx == 0.0);  // and its release stopped the robot
  CHECK_FALSE(procman.poll().has_value());
  procman.signal(SIGINT);
  CHECK(procman.waitFor(15s).value_or(-1) == 0);
  if (*browser.poll() != 0) FAIL("browser check failed; see " << log);
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
