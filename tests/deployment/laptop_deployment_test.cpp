// The multi-host deployments of configs/procman/: robot.yaml (the robot's drivers) and
// laptop.yaml (robot and laptop). In both, cairn-cmd-mux on the robot is what drives the base
// (CMD_VEL): the planner and the dashboard's teleop, on the laptop, reach it as CMD_VEL_NAV
// and CMD_VEL_TELEOP. laptop.yaml runs here under cairn-procman up (a deputy for each host
// in one process, on this machine's loopback): teleop turns the simulated robot through the
// mux and its release stops it; then a goal sent as the dashboard sends a click is driven by
// the planner through the mux.

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "control/deployment.h"
#include "core/angles.h"
#include "navigation_watch.h"
#include "sim_deployment.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {

using namespace std::chrono_literals;

TEST_CASE("robot.yaml and laptop.yaml run cairn-cmd-mux on the robot, the base's only commander") {
  for (const auto& [file, base] : {std::pair{"configs/procman/robot.yaml", "base"}, {"configs/procman/laptop.yaml", "sensors"}}) {
    INFO(file);
    const procman::Deployment deployment = procman::loadDeployment(file);
    const procman::CommandOptions* mux = deployment.find("cmd_mux");
    REQUIRE(mux);
    CHECK(mux->exec.find("cairn-cmd-mux --config configs/cmd_mux.yaml") != std::string::npos);
    REQUIRE(deployment.find(base));
    CHECK(mux->host == deployment.find(base)->host);
    for (const procman::CommandOptions& command : deployment.commands) {
      // Everything that commands the robot goes to one of the mux's inputs.
      if (command.exec.find("cairn-planner") != std::string::npos) CHECK(command.exec.find("configs/planner/mapping.yaml") != std::string::npos);
      if (command.exec.find("cairn-dashboard") != std::string::npos) CHECK(command.exec.find("configs/dashboard/teleop.yaml") != std::string::npos);
    }
  }
}

TEST_CASE("laptop.yaml: teleop and the planner on the laptop drive the robot through the mux") {
  const std::string dir = testing::freshDir("laptop_deployment");
  const std::string file = testing::deploymentForTest("configs/procman/laptop.yaml", dir, 0);
  const testing::DeploymentRun run = testing::upDeployment(file, dir, 41, "laptop-test-token");
  testing::ChildProcess& procman = *run.procman;
  bus::LcmBus bus(run.url);
  testing::NavigationWatch watch(bus);
  const auto pump = [&] { watch.pump(); };
  REQUIRE(testing::waitUntil([&] { return watch.started(); }, pump, 90s));

  // Teleop (as the page sends a held key) turns the robot through the mux.
  const double start_yaw = watch.truth.yaw_rad;
  twist_command_t turn{};
  turn.yaw_rate_radps = 0.7;
  REQUIRE(testing::waitUntil(
      [&] { return watch.mux_holder == "teleop" && std::abs(wrapAngle(watch.truth.yaw_rad - start_yaw)) > 0.3; },
      [&] { watch.teleop(turn); }, 20s));
  CHECK(watch.cmd_vel.yaw_rate_radps == 0.7);
  watch.releaseTeleop();  // the stop goes out, then the mux hands back
  REQUIRE(testing::waitUntil([&] { return watch.cmd_vel.yaw_rate_radps == 0.0 && watch.cmd_vel.vx_mps == 0.0; }, pump, 5s));
  REQUIRE(testing::waitUntil([&] { return watch.mux_holder != "teleop"; }, pump, 10s));

  // A goal 1.5 m ahead: the planner on the laptop drives the robot forward through the mux.
  goal_t goal{};
  goal.frame_id = "map";
  goal.x_m = watch.pose_map.x_m + 1.5 * std::cos(watch.pose_map.yaw_rad);
  goal.y_m = watch.pose_map.y_m + 1.5 * std::sin(watch.pose_map.yaw_rad);
  goal.tolerance_m = 0.2;
  const bool taken = watch.sendGoal(goal, 30s);
  INFO("planner: " << watch.status.state << " (" << watch.status.reason << "), plan " << watch.status.plan_status);
  REQUIRE(taken);
  watch.max_cmd_vx = 0.0;
  REQUIRE(testing::waitUntil([&] { return watch.mux_holder == "nav" && watch.max_cmd_vx > 0.05; }, pump, 30s));

  procman.signal(SIGINT);
  REQUIRE(procman.waitFor(60s).value_or(-1) == 0);
  const bool logged = !testing::deploymentLogs(dir).empty();  // the laptop's logger
  CHECK(logged);
  if (logged) std::filesystem::remove_all(dir);
}

}  // namespace cairn
