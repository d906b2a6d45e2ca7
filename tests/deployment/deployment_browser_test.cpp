// The main job in a browser: the default deployment (configs/procman/sim.yaml) under
// cairn-procman, and Chromium (tests/dashboard/browser_goal.mjs) clicking a goal with a
// drag for its heading on the dashboard's map, as a user does. The robot must get there
// (judged on the simulator's GROUND_TRUTH), the page must draw the goal and the path, and
// the deployment's log must hold GOAL, PATH and CMD_VEL.

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include <Eigen/Core>

#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "cairn/goal_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "core/angles.h"
#include "sim_deployment.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {

using namespace std::chrono_literals;

TEST_CASE("browser: a goal clicked with a heading on the dashboard of the default deployment is reached") {
  const std::string dir = testing::freshDir("deployment_browser");
  const int port = 30000 + (getpid() + 7) % 20000;
  const std::string file = testing::deploymentForTest("configs/procman/sim.yaml", dir, port);
  const std::string token = "deployment-browser-token";
  const testing::DeploymentRun run = testing::upDeployment(file, dir, 31, token);
  const std::string& url = run.url;
  testing::ChildProcess& procman = *run.procman;
  bus::LcmBus bus(url);
  pose2_stamped_t pose_map{}, truth{}, truth_at_goal{}, pose_at_goal{};
  std::optional<goal_t> goal;
  planner_status_t status{};
  bus.subscribe<pose2_stamped_t>("POSE_MAP", [&](const pose2_stamped_t& m) { pose_map = m; });
  bus.subscribe<pose2_stamped_t>("GROUND_TRUTH", [&](const pose2_stamped_t& m) { truth = m; });
  bus.subscribe<planner_status_t>("PLANNER_STATUS", [&](const planner_status_t& m) { status = m; });
  bus.subscribe<goal_t>("GOAL", [&](const goal_t& m) {
    if (goal) return;
    goal = m;
    pose_at_goal = pose_map;  // where the robot was when the page sent it
    truth_at_goal = truth;
  });
  const auto pump = [&] { bus.handle(10); };

  const std::string source = testing::sourceDir();
  ::setenv("PLAYWRIGHT_CORE", (source + "/processes/dashboard/web/node_modules/playwright-core").c_str(), 1);
  testing::ChildProcess browser({"node", source + "/tests/dashboard/browser_goal.mjs",
                                 "http://127.0.0.1:" + std::to_string(port) + "/?token=" + token,
                                 testing::binDir() + "/../deployment_goal.png"},
                                dir + "/browser.log");
  REQUIRE(testing::waitUntil([&] { return browser.poll().has_value(); }, pump, 180s));
  const int browser_code = *browser.poll();
  // The page said "reached"; the planner's own status and the simulator's truth agree.
  REQUIRE(testing::waitUntil([&] { return status.state == "reached" || browser_code != 0; }, pump, 5s));
  REQUIRE(goal);
  CHECK(goal->has_yaw);
  CHECK(status.state == "reached");
  // The goal relative to the robot when it was clicked, in the map frame, against the
  // robot's motion since then in the simulator's world frame.
  const double dx = goal->x_m - pose_at_goal.x_m, dy = goal->y_m - pose_at_goal.y_m;
  const double c = std::cos(-pose_at_goal.yaw_rad), s = std::sin(-pose_at_goal.yaw_rad);
  const Eigen::Vector2d goal_in_start(c * dx - s * dy, s * dx + c * dy);
  const double tc = std::cos(-truth_at_goal.yaw_rad), ts = std::sin(-truth_at_goal.yaw_rad);
  const double mx = truth.x_m - truth_at_goal.x_m, my = truth.y_m - truth_at_goal.y_m;
  const Eigen::Vector2d moved_in_start(tc * mx - ts * my, ts * mx + tc * my);
  INFO("goal at " << goal_in_start.transpose() << " from the robot, moved " << moved_in_start.transpose());
  CHECK(goal_in_start.norm() == Approx(1.5).margin(0.1));  // 1.5 m ahead, as the page clicked it
  CHECK((moved_in_start - goal_in_start).norm() < 0.35);
  CHECK(std::abs(wrapAngle((truth.yaw_rad - truth_at_goal.yaw_rad) - (goal->yaw_rad - pose_at_goal.yaw_rad))) < 0.2);

  procman.signal(SIGINT);
  REQUIRE(procman.waitFor(60s).value_or(-1) == 0);
  std::map<std::string, int> logged;
  for (const std::string& log : testing::deploymentLogs(dir)) {
    bus::LogReader reader(log);
    while (auto event = reader.next()) ++logged[event->channel];
  }
  CHECK(logged["GOAL"] >= 1);
  CHECK(logged["PATH"] >= 1);
  CHECK(logged["CMD_VEL"] > 10);
  if (browser_code != 0) FAIL("browser check failed; see " << dir << "/browser.log");
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
