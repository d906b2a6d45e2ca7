// The default deployment, as scripts/run.sh starts it: configs/procman/sim.yaml under
// cairn-procman, with only its paths moved into a temporary folder (binaries of this
// build, the log, the dashboard on any free port). A goal a few metres ahead in space the
// mapper has not seen yet is sent as the dashboard sends a click with a drag (position
// and heading, in the map frame); the planner must take the robot there.

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <Eigen/Core>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "core/angles.h"
#include "core/time.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

// The default deployment with this build's binaries, the log in `dir` and the dashboard
// on a free port; everything else as in the file.
std::string deployment(const std::string& dir) {
  std::ifstream in("configs/procman/sim.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s = std::regex_replace(s, std::regex("exec: build/bin/"), "exec: " + testing::binDir() + "/");
  s = std::regex_replace(s, std::regex(" logs/"), " " + dir + "/");
  s = std::regex_replace(s, std::regex("(cairn-dashboard --config configs/dashboard.yaml)"), "$1 --port 0");
  const std::string path = dir + "/sim.yaml";
  std::ofstream(path) << s;
  return path;
}

}  // namespace

TEST_CASE("the default deployment takes the robot to a goal in unmapped space, with its heading") {
  const std::string dir = testing::tempPath("deployment", "run");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = deployment(dir);
  const std::string url = "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + 29) % 20000) + "?ttl=0";
  ::setenv("LCM_DEFAULT_URL", url.c_str(), 1);
  ::setenv("CAIRN_DASHBOARD_TOKEN", "deployment-test-token", 1);
  testing::ChildProcess procman({testing::binDir() + "/cairn-procman", "up", file, "--lcm-url", url, "--no-stdin",
                                 "--log-dir", dir + "/logs"},
                                dir + "/procman.log");
  bus::LcmBus bus(url);
  planner_status_t status{};
  pose2_stamped_t pose_map{}, truth{};
  std::set<std::string> alive;  // processes whose STATUS_* arrived
  bus.subscribe<planner_status_t>("PLANNER_STATUS", [&](const planner_status_t& m) { status = m; });
  bus.subscribe<pose2_stamped_t>("POSE_MAP", [&](const pose2_stamped_t& m) { pose_map = m; });
  bus.subscribe<pose2_stamped_t>("GROUND_TRUTH", [&](const pose2_stamped_t& m) { truth = m; });
  bus.subscribe<process_status_t>("STATUS_.*", [&](const process_status_t& m) { alive.insert(m.name); });
  const auto pump = [&] { bus.handle(10); };

  // Every process of the deployment reports, the mapper has a pose, the planner a map.
  const std::set<std::string> expected{"sim", "feature-extractor", "fusion", "mapper", "planner", "dashboard"};
  const auto all_alive = [&] {
    for (const std::string& name : expected) {
      if (!alive.count(name)) return false;
    }
    return true;
  };
  REQUIRE(testing::waitUntil([&] { return all_alive() && pose_map.utime != 0 && status.utime != 0; }, pump, 90s));

  // 2.5 m ahead of the robot in the map frame, to be reached facing left of where it started.
  const Eigen::Vector2d start_truth(truth.x_m, truth.y_m);
  const double start_yaw = truth.yaw_rad;
  goal_t goal{};
  goal.utime = wallUtime();
  goal.frame_id = "map";
  goal.x_m = pose_map.x_m + 2.5 * std::cos(pose_map.yaw_rad);
  goal.y_m = pose_map.y_m + 2.5 * std::sin(pose_map.yaw_rad);
  goal.has_yaw = true;
  goal.yaw_rad = wrapAngle(pose_map.yaw_rad + M_PI / 2);
  goal.tolerance_m = 0.2;
  const int accepted = status.goals_accepted;
  Utime sent = 0;
  // A GOAL sent before the planner subscribed is lost (UDP), and one sent before the
  // mapper's first MAP reached the planner is refused as no_map, as a click would be:
  // send again until it is taken or refused for another reason.
  REQUIRE(testing::waitUntil(
      [&] { return status.goals_accepted > accepted || (status.state == "rejected" && status.plan_status != "no_map"); },
      [&] {
        if (wallUtime() - sent > 1'000'000) {
          bus.publish("GOAL", goal);
          sent = wallUtime();
        }
        pump();
      },
      30s));
  INFO("planner: " << status.state << " (" << status.reason << "), plan " << status.plan_status);
  REQUIRE(status.goals_accepted > accepted);
  REQUIRE(testing::waitUntil([&] { return status.state == "reached" || status.state == "failed"; }, pump, 120s));
  CHECK(status.state == "reached");
  // Judged on the simulator's truth, in its own frame: the displacement and the turn.
  const Eigen::Vector2d moved = Eigen::Vector2d(truth.x_m, truth.y_m) - start_truth;
  CHECK(moved.norm() == Approx(2.5).margin(0.35));
  CHECK(std::abs(wrapAngle(truth.yaw_rad - start_yaw - M_PI / 2)) < 0.2);

  procman.signal(SIGINT);
  REQUIRE(procman.waitFor(60s).value_or(-1) == 0);
  // The logger recorded the run.
  bool logged = false;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    // cairn-sim-<time>.lcmlog, with a split number when lcm-logger splits.
    if (entry.path().filename().string().find(".lcmlog") != std::string::npos && entry.file_size() > 0) logged = true;
  }
  CHECK(logged);
  if (logged) std::filesystem::remove_all(dir);
}

}  // namespace cairn
