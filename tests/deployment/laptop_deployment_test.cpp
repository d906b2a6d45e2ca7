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
#include <set>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "control/deployment.h"
#include "core/angles.h"
#include "core/time.h"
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
  planner_status_t status{};
  pose2_stamped_t pose_map{}, truth{};
  std::set<std::string> alive;
  std::string mux_holder;
  twist_command_t cmd_vel{};
  double max_cmd_vx = 0.0;
  bus.subscribe<planner_status_t>("PLANNER_STATUS", [&](const planner_status_t& m) { status = m; });
  bus.subscribe<pose2_stamped_t>("POSE_MAP", [&](const pose2_stamped_t& m) { pose_map = m; });
  bus.subscribe<pose2_stamped_t>("GROUND_TRUTH", [&](const pose2_stamped_t& m) { truth = m; });
  bus.subscribe<process_status_t>("STATUS_.*", [&](const process_status_t& m) {
    alive.insert(m.name);
    if (m.name == "cmd-mux") mux_holder = m.state;
  });
  bus.subscribe<twist_command_t>("CMD_VEL", [&](const twist_command_t& m) {
    cmd_vel = m;
    max_cmd_vx = std::max(max_cmd_vx, m.vx_mps);
  });
  const auto pump = [&] { bus.handle(10); };
  const std::set<std::string> expected{"sim", "feature-extractor", "fusion", "mapper", "planner", "cmd-mux", "dashboard"};
  REQUIRE(testing::waitUntil(
      [&] {
        for (const std::string& name : expected) {
          if (!alive.count(name)) return false;
        }
        return pose_map.utime != 0 && status.utime != 0 && truth.utime != 0;
      },
      pump, 90s));

  // Teleop (as the page sends a held key, 20 Hz) turns the robot through the mux.
  const double start_yaw = truth.yaw_rad;
  twist_command_t turn{};
  turn.yaw_rate_radps = 0.7;
  Utime teleop_sent = 0;
  const auto teleop = [&](const twist_command_t& cmd) {
    if (wallUtime() - teleop_sent > 50'000) {
      twist_command_t stamped = cmd;
      stamped.utime = teleop_sent = wallUtime();
      bus.publish("CMD_VEL_TELEOP", stamped);
    }
    pump();
  };
  REQUIRE(testing::waitUntil([&] { return mux_holder == "teleop" && std::abs(wrapAngle(truth.yaw_rad - start_yaw)) > 0.3; },
                             [&] { teleop(turn); }, 20s));
  CHECK(cmd_vel.yaw_rate_radps == 0.7);
  teleop_sent = 0;
  teleop(twist_command_t{});  // released: the stop goes out, then the mux hands back
  REQUIRE(testing::waitUntil([&] { return cmd_vel.yaw_rate_radps == 0.0 && cmd_vel.vx_mps == 0.0; }, pump, 5s));
  REQUIRE(testing::waitUntil([&] { return mux_holder != "teleop"; }, pump, 10s));

  // A goal 1.5 m ahead: the planner on the laptop drives the robot forward through the mux.
  goal_t goal{};
  goal.frame_id = "map";
  goal.x_m = pose_map.x_m + 1.5 * std::cos(pose_map.yaw_rad);
  goal.y_m = pose_map.y_m + 1.5 * std::sin(pose_map.yaw_rad);
  goal.tolerance_m = 0.2;
  const int accepted = status.goals_accepted;
  Utime sent = 0;
  REQUIRE(testing::waitUntil(
      [&] { return status.goals_accepted > accepted || (status.state == "rejected" && status.plan_status != "no_map"); },
      [&] {
        if (wallUtime() - sent > 1'000'000) {  // lost before the planner subscribed, or refused before its first MAP
          goal.utime = sent = wallUtime();
          bus.publish("GOAL", goal);
        }
        pump();
      },
      30s));
  INFO("planner: " << status.state << " (" << status.reason << "), plan " << status.plan_status);
  REQUIRE(status.goals_accepted > accepted);
  max_cmd_vx = 0.0;
  REQUIRE(testing::waitUntil([&] { return mux_holder == "nav" && max_cmd_vx > 0.05; }, pump, 30s));

  procman.signal(SIGINT);
  REQUIRE(procman.waitFor(60s).value_or(-1) == 0);
  const bool logged = !testing::deploymentLogs(dir).empty();  // the laptop's logger
  CHECK(logged);
  if (logged) std::filesystem::remove_all(dir);
}

}  // namespace cairn
