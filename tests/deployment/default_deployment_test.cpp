// The default deployment, as scripts/run.sh starts it: configs/procman/sim.yaml under
// cairn-procman, with only its paths moved into a temporary folder (binaries of this
// build, the log, the dashboard on any free port). A goal a few metres ahead in space the
// mapper has not seen yet is sent as the dashboard sends a click with a drag (position
// and heading, in the map frame); the planner must take the robot there. On the way,
// teleop (CMD_VEL_TELEOP, as the dashboard's pad sends it) takes over through cairn-cmd-mux
// and, released, hands the robot back to the planner.

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>

#include <Eigen/Core>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "core/angles.h"
#include "core/time.h"
#include "navigation_watch.h"
#include "sim_deployment.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

}  // namespace

TEST_CASE("the default deployment takes the robot to a goal in unmapped space, with its heading") {
  const std::string dir = testing::freshDir("deployment");
  const std::string file = testing::deploymentForTest("configs/procman/sim.yaml", dir, 0);
  const testing::DeploymentRun run = testing::upDeployment(file, dir, 29, "deployment-test-token");
  const std::string& url = run.url;
  testing::ChildProcess& procman = *run.procman;
  bus::LcmBus bus(url);
  testing::NavigationWatch watch(bus);
  const planner_status_t& status = watch.status;
  const pose2_stamped_t &pose_map = watch.pose_map, &truth = watch.truth;
  const twist_command_t& cmd_vel = watch.cmd_vel;
  int nav_commands = 0;  // the planner's, while teleop holds CMD_VEL
  bus.subscribe<twist_command_t>("CMD_VEL_NAV", [&](const twist_command_t&) { ++nav_commands; });
  const auto pump = [&] { watch.pump(); };

  // Every process of the deployment reports, the mapper has a pose, the planner a map.
  REQUIRE(testing::waitUntil([&] { return watch.started(); }, pump, 90s));

  // 2.5 m ahead of the robot in the map frame, to be reached facing left of where it started.
  const Eigen::Vector2d start_truth(truth.x_m, truth.y_m);
  const double start_yaw = truth.yaw_rad;
  goal_t goal{};
  goal.frame_id = "map";
  goal.x_m = pose_map.x_m + 2.5 * std::cos(pose_map.yaw_rad);
  goal.y_m = pose_map.y_m + 2.5 * std::sin(pose_map.yaw_rad);
  goal.has_yaw = true;
  goal.yaw_rad = wrapAngle(pose_map.yaw_rad + M_PI / 2);
  goal.tolerance_m = 0.2;
  const bool taken = watch.sendGoal(goal, 30s);
  INFO("planner: " << status.state << " (" << status.reason << "), plan " << status.plan_status);
  REQUIRE(taken);

  // The planner drives through the mux; then teleop turns the robot in place: the base
  // follows teleop while the planner still commands, and the key's release stops it.
  REQUIRE(testing::waitUntil([&] { return watch.mux_holder == "nav" && status.state == "following"; }, pump, 30s));
  twist_command_t turn{};
  turn.yaw_rate_radps = 0.7;
  REQUIRE(testing::waitUntil(
      [&] { return watch.mux_holder == "teleop" && cmd_vel.yaw_rate_radps == 0.7 && cmd_vel.vx_mps == 0.0; },
      [&] { watch.teleop(turn); }, 10s));
  nav_commands = 0;
  REQUIRE(testing::waitUntil([&] { return nav_commands >= 5; }, [&] { watch.teleop(turn); }, 10s));
  CHECK(cmd_vel.yaw_rate_radps == 0.7);  // the planner's commands did not reach the base
  CHECK(status.active);
  watch.releaseTeleop();  // one stop, then silence
  REQUIRE(testing::waitUntil([&] { return cmd_vel.yaw_rate_radps == 0.0 && cmd_vel.vx_mps == 0.0; }, pump, 5s));
  REQUIRE(testing::waitUntil([&] { return watch.mux_holder == "nav"; }, pump, 10s));
  REQUIRE(testing::waitUntil([&] { return status.state == "reached" || status.state == "failed"; }, pump, 120s));
  CHECK(status.state == "reached");
  // Judged on the simulator's truth, in its own frame: the displacement and the turn.
  const Eigen::Vector2d moved = Eigen::Vector2d(truth.x_m, truth.y_m) - start_truth;
  CHECK(moved.norm() == Approx(2.5).margin(0.35));
  CHECK(std::abs(wrapAngle(truth.yaw_rad - start_yaw - M_PI / 2)) < 0.2);

  procman.signal(SIGINT);
  REQUIRE(procman.waitFor(60s).value_or(-1) == 0);
  // The logger recorded the run.
  const bool logged = !testing::deploymentLogs(dir).empty();
  CHECK(logged);
  if (logged) std::filesystem::remove_all(dir);
}

}  // namespace cairn
