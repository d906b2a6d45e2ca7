// cairn-planner with cairn-sim over real LCM: the robot reaches a sequence of goals
// around the default world without touching a wall; bad goals and stale input stop it
// with a clear PLANNER_STATUS.
//
// Without SLAM the planner follows ODOM_WHEEL (odom frame, identity at the sim's start
// pose), so the test hands it the world rasterized in the odom frame; the test alone
// reads GROUND_TRUTH, to judge.

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "cairn/process_status_t.hpp"
#include "cairn/twist_command_t.hpp"
#include "planner_messages.h"
#include "sim/sim_options.h"
#include "sim/simulator.h"
#include "support/process.h"
#include "testing/catch.h"
#include "world_grid.h"

namespace cairn {
namespace {

using namespace std::chrono_literals;

const char* kSimConfig = "configs/sim/planner_test.yaml";

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cairn_planner_test_" + std::to_string(getpid()) + "_" + name)).string();
}

// cairn-sim and cairn-planner on one port, and what they publish.
struct Stack {
  bus::LcmBus bus;
  Eigen::Vector2d p_world_odom;  // the sim's start: odom = world - p_world_odom
  std::unique_ptr<testing::ChildProcess> sim, planner;
  cairn::planner_status_t status{};
  cairn::pose2_stamped_t truth{};
  cairn::twist_command_t cmd{};
  int collisions = -1;
  int cmd_count = 0;
  int64_t goal_non_finite = 0;  // GOALs the planner's bus refused as not finite
  bool touched_wall = false;
  std::shared_ptr<const sim::World> world;
  cairn::occupancy_grid_t map;
  Utime last_map = 0;
  bool republish_map = true;
  std::string sonar_reason;  // the last PLANNER_STATUS reason that named the sonar

  explicit Stack(int port_offset, const std::string& sim_config = kSimConfig)
      : bus("udpm://239.255.76.67:" + std::to_string(20000 + (getpid() + port_offset) % 20000) + "?ttl=0") {
    const auto sim_options = options::loadFile<sim::SimOptions>(sim_config);
    p_world_odom = {sim_options.initial_pose_xyyaw.x, sim_options.initial_pose_xyyaw.y};
    REQUIRE(sim_options.initial_pose_xyyaw.yaw == 0.0);  // the grid cannot rotate
    world = sim::loadWorld(sim_options.world);
    map = planner::toMsg(0, planner_test::worldGrid(sim_options.world.segments_file, -p_world_odom), true);
    bus.subscribe<cairn::planner_status_t>("PLANNER_STATUS", [this](const auto& msg) {
      status = msg;
      if (msg.reason.rfind("sonar:", 0) == 0) sonar_reason = msg.reason;
    });
    bus.subscribe<cairn::twist_command_t>("CMD_VEL", [this](const auto& msg) {
      cmd = msg;
      ++cmd_count;
    });
    bus.subscribe<cairn::pose2_stamped_t>("GROUND_TRUTH", [this](const auto& msg) {
      truth = msg;
      if (!world->isFree({msg.x_m, msg.y_m}, 0.2)) touched_wall = true;  // the robot's footprint
    });
    bus.subscribe<cairn::process_status_t>("STATUS_PLANNER", [this](const auto& msg) {
      for (const auto& c : msg.channels) {
        if (c.channel == "GOAL") goal_non_finite = c.rejected_non_finite;
      }
    });
    bus.subscribe<cairn::process_status_t>("STATUS_SIM", [this](const auto& msg) {
      const auto at = msg.state.find("collisions: ");
      if (at != std::string::npos) collisions = std::stoi(msg.state.substr(at + 12));
    });
    const std::string url = bus.url(), log = tempPath("children.txt");
    sim = std::make_unique<testing::ChildProcess>(
        std::vector<std::string>{testing::binDir() + "/cairn-sim", "--config", sim_config, "--lcm-url", url, "--speed", "2"}, log);
    planner = std::make_unique<testing::ChildProcess>(
        std::vector<std::string>{testing::binDir() + "/cairn-planner", "--config", "tests/planner/planner_sim.yaml", "--lcm-url", url},
        log);
    REQUIRE(testing::waitUntil([this] { return collisions >= 0 && status.utime != 0; }, [this] { pump(); }, 15s));
    // The planner has the map once a goal far outside it is refused for being outside it,
    // not for want of a map (on a loaded machine the first MAP can arrive after the first status).
    Utime last_probe = 0;
    REQUIRE(testing::waitUntil([this] { return status.plan_status == "goal_outside_map"; },
                               [&] {
                                 if (wallUtime() - last_probe > 500'000) {
                                   sendGoal(1000.0, 1000.0);
                                   last_probe = wallUtime();
                                 }
                                 pump();
                               },
                               30s));
  }

  void pump() {
    // MAP is republished as a mapper would; the same map again changes nothing.
    if (republish_map && wallUtime() - last_map > 1'000'000) {
      bus.publish("MAP", map);
      last_map = wallUtime();
    }
    bus.handle(10);
  }

  void sendGoal(double x_world, double y_world, double tolerance = 0.2) {
    cairn::goal_t goal{};
    goal.utime = wallUtime();
    goal.frame_id = "map";
    goal.x_m = x_world - p_world_odom.x();
    goal.y_m = y_world - p_world_odom.y();
    goal.tolerance_m = tolerance;
    bus.publish("GOAL", goal);
  }

  bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds deadline) {
    return testing::waitUntil(done, [this] { pump(); }, deadline);
  }
};

}  // namespace

TEST_CASE("cairn-planner drives cairn-sim through a sequence of goals without touching a wall") {
  Stack stack(11);
  // Along the south corridor, up the east one, into the hall and back west on the north.
  const std::vector<Eigen::Vector2d> goals{{15.0, 5.0}, {25.0, 9.5}, {33.0, 18.0}, {25.0, 17.0}, {14.0, 21.0}};
  int reached = 0;
  for (const Eigen::Vector2d& goal : goals) {
    INFO("goal " << goal.transpose());
    const int accepted = stack.status.goals_accepted;
    stack.sendGoal(goal.x(), goal.y());
    REQUIRE(stack.waitFor([&] { return stack.status.goals_accepted == accepted + 1; }, 5s));
    REQUIRE(stack.waitFor([&] { return stack.status.state == "reached" || stack.status.state == "failed"; }, 90s));
    CHECK(stack.status.state == "reached");
    CHECK((Eigen::Vector2d(stack.truth.x_m, stack.truth.y_m) - goal).norm() < 0.35);
    ++reached;
  }
  CHECK(reached == static_cast<int>(goals.size()));
  CHECK_FALSE(stack.touched_wall);
  REQUIRE(stack.waitFor([&] { return stack.collisions >= 0; }, 2s));
  CHECK(stack.collisions == 0);
  stack.planner->signal(SIGINT);
  CHECK(stack.planner->waitFor(5s).value_or(-1) == 0);
}

TEST_CASE("cairn-planner stops the robot with a clear PLANNER_STATUS on bad goals, an empty map and stale input") {
  Stack stack(13);
  const auto expectRejected = [&](double x, double y, const std::string& why, double tolerance = 0.2) {
    INFO(why);
    const int rejected = stack.status.goals_rejected;
    stack.sendGoal(x, y, tolerance);
    REQUIRE(stack.waitFor([&] { return stack.status.goals_rejected == rejected + 1; }, 5s));
    CHECK(stack.status.state == "rejected");
    CHECK(stack.status.plan_status == why);
    CHECK_FALSE(stack.status.active);
  };
  expectRejected(100.0, 5.0, "goal_outside_map");
  expectRejected(12.0, 8.0, "goal_in_collision");  // on the wall x = 12
  // A NaN goal stops at the planner's bus and is counted there.
  stack.sendGoal(std::nan(""), 5.0);
  REQUIRE(stack.waitFor([&] { return stack.goal_non_finite == 1; }, 5s));
  expectRejected(20.0, 5.0, "invalid_input", -1.0);  // a negative tolerance

  // An empty map replaces the world: no goal can be accepted until the map returns.
  stack.republish_map = false;
  cairn::occupancy_grid_t empty = stack.map;
  empty.width = empty.height = 0;
  empty.compression = 0;
  empty.num_bytes = 0;
  empty.data.clear();
  stack.bus.publish("MAP", empty);
  expectRejected(20.0, 5.0, "no_map");
  stack.republish_map = true;
  stack.bus.publish("MAP", stack.map);  // before the next goal, on the same socket

  // A good goal, then a bad one: the bad one cancels it and the robot is told to stop.
  stack.sendGoal(20.0, 5.0);
  REQUIRE(stack.waitFor([&] { return stack.status.state == "following" && stack.cmd.vx_mps > 0.1; }, 10s));
  expectRejected(100.0, 5.0, "goal_outside_map");
  REQUIRE(stack.waitFor([&] { return stack.cmd.vx_mps == 0.0 && stack.cmd.yaw_rate_radps == 0.0; }, 2s));

  // The simulator dies while the robot drives: the watchdog stops it.
  stack.sendGoal(20.0, 5.0);
  REQUIRE(stack.waitFor([&] { return stack.status.state == "following" && stack.cmd.vx_mps > 0.1; }, 10s));
  stack.sim->signal(SIGINT);
  REQUIRE(stack.sim->waitFor(5s).value_or(-1) == 0);
  REQUIRE(stack.waitFor([&] { return stack.status.state == "stale_input"; }, 5s));
  // Both the pose and the scan stop with the simulator; whichever times out first is named.
  CHECK((stack.status.reason == "pose stale" || stack.status.reason == "scan stale"));
  const int sent = stack.cmd_count;
  REQUIRE(stack.waitFor([&] { return stack.cmd_count > sent + 3; }, 3s));
  CHECK(stack.cmd.vx_mps == 0.0);
  CHECK(stack.cmd.yaw_rate_radps == 0.0);
}

TEST_CASE("a glass pane across the corridor: the lidar sees through it, the sonar stops the robot short of it") {
  // The default world with a pane across the south corridor at x = 9, which the map (as a
  // lidar would build it) does not have; the robot carries the sonar ring.
  const std::string world = tempPath("glass.world"), config = tempPath("glass_sim.yaml");
  {
    std::ifstream in("configs/worlds/default.world");
    std::ofstream out(world);
    out << in.rdbuf() << "\n9 4 9 6 glass\n";
    std::ofstream(config) << "extends: " << std::filesystem::absolute(kSimConfig).string() << "\n"
                          << "world: {segments_file: " << world << "}\nsonar: {enabled: true}\n";
  }
  Stack stack(17, config);
  stack.sendGoal(15.0, 5.0);
  // Until the robot stands still before the pane, held there by the sonar.
  REQUIRE(stack.waitFor([&] { return !stack.sonar_reason.empty() && stack.truth.x_m > 7.5 && stack.cmd.vx_mps == 0.0; }, 60s));
  INFO(stack.sonar_reason);
  CHECK(stack.truth.x_m + 0.2 < 9.0);
  CHECK_FALSE(stack.touched_wall);
  REQUIRE(stack.waitFor([&] { return stack.collisions >= 0; }, 2s));
  CHECK(stack.collisions == 0);
  std::filesystem::remove(world);
  std::filesystem::remove(config);
}

}  // namespace cairn
