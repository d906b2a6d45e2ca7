// configs/procman/sim_localize.yaml under cairn-procman: the simulated world's map saved
// by the deployment's `map` command, cairn-localizer finding the robot on it with no
// initial pose, and the planner (on POSE_LOCALIZED) taking it to a goal sent as the
// dashboard sends a click. The localizer serves the map it loaded on MAP (the dashboard's
// map layer), again at its bounded rate for late subscribers. Only paths move: binaries, the log and the map file into a
// temporary folder, the dashboard on a free port.

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <Eigen/Core>

#include "bus/grid_conversion.h"
#include "bus/lcm_bus.h"
#include "bus/log_file.h"
#include "cairn/goal_t.hpp"
#include "cairn/localization_status_t.hpp"
#include "cairn/occupancy_grid_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "core/time.h"
#include "localization/localization_map.h"
#include "sim_deployment.h"
#include "support/process.h"
#include "testing/catch.h"

namespace cairn {

using namespace std::chrono_literals;

TEST_CASE("the saved-map deployment localizes the robot and drives it to a goal") {
  const std::string dir = testing::freshDir("localize_deployment");
  const std::string source = testing::sourceDir();
  // The deployment's localizer and planner presets, with the map where `map` writes it here.
  std::ofstream(dir + "/localizer.yaml") << "extends: " << source << "/configs/localizer/saved_map.yaml\n"
                                         << "process: {map_file: " << dir << "/sim_world.yaml}\n";
  std::ofstream(dir + "/planner.yaml") << "extends: " << source << "/configs/planner/saved_map.yaml\n"
                                       << "map_file: " << dir << "/sim_world.yaml\n";
  const std::string file = testing::deploymentForTest(
      "configs/procman/sim_localize.yaml", dir, 0,
      {{"configs/localizer/saved_map.yaml", dir + "/localizer.yaml"}, {"configs/planner/saved_map.yaml", dir + "/planner.yaml"}});
  const testing::DeploymentRun run = testing::upDeployment(file, dir, 37, "localize-test-token");
  const std::string& url = run.url;
  testing::ChildProcess& procman = *run.procman;
  bus::LcmBus bus(url);
  planner_status_t status{};
  localization_status_t localization{};
  pose2_stamped_t pose{}, truth{};
  occupancy_grid_t map{};
  int maps = 0;
  bus.subscribe<occupancy_grid_t>("MAP", [&](const occupancy_grid_t& m) {
    map = m;
    ++maps;
  });
  bus.subscribe<planner_status_t>("PLANNER_STATUS", [&](const planner_status_t& m) { status = m; });
  bus.subscribe<localization_status_t>("LOCALIZATION_STATUS", [&](const localization_status_t& m) { localization = m; });
  bus.subscribe<pose2_stamped_t>("POSE_LOCALIZED", [&](const pose2_stamped_t& m) { pose = m; });
  bus.subscribe<pose2_stamped_t>("GROUND_TRUTH", [&](const pose2_stamped_t& m) { truth = m; });
  const auto pump = [&] { bus.handle(10); };

  // Localized: tracking, and where the simulator says (the map is the world's, in its frame).
  REQUIRE(testing::waitUntil([&] { return localization.state == "tracking" && pose.utime != 0 && status.utime != 0; }, pump, 90s));
  INFO("localized at " << pose.x_m << ", " << pose.y_m << "; truth " << truth.x_m << ", " << truth.y_m);
  REQUIRE(std::hypot(pose.x_m - truth.x_m, pose.y_m - truth.y_m) < 0.3);

  // The map on the bus is the saved one, cell for cell, and it comes again (no latching in LCM).
  REQUIRE(testing::waitUntil([&] { return maps >= 2; }, pump, 30s));
  const localization::MapLoadResult saved = localization::loadMap(dir + "/sim_world.yaml");
  REQUIRE(saved.map);
  std::vector<int8_t> cells;
  std::string error;
  REQUIRE(bus::gridCells(map, &cells, &error));
  CHECK(map.frame_id == "map");
  CHECK(map.width == saved.map->width);
  CHECK(map.height == saved.map->height);
  CHECK(map.resolution_m == Approx(saved.map->resolution_m));
  CHECK(map.origin_x_m == Approx(saved.map->origin_x_m));
  CHECK(map.origin_y_m == Approx(saved.map->origin_y_m));
  CHECK(cells == saved.map->cells);

  goal_t goal{};
  goal.frame_id = "map";
  goal.x_m = pose.x_m + 1.5 * std::cos(pose.yaw_rad);
  goal.y_m = pose.y_m + 1.5 * std::sin(pose.yaw_rad);
  goal.tolerance_m = 0.2;
  Utime sent = 0;
  REQUIRE(testing::waitUntil([&] { return status.goals_accepted > 0 || status.state == "rejected"; },
                             [&] {
                               if (wallUtime() - sent > 1'000'000) {  // a GOAL before the planner subscribed is lost
                                 goal.utime = sent = wallUtime();
                                 bus.publish("GOAL", goal);
                               }
                               pump();
                             },
                             30s));
  INFO("planner: " << status.state << " (" << status.reason << "), plan " << status.plan_status);
  REQUIRE(status.goals_accepted > 0);
  REQUIRE(testing::waitUntil([&] { return status.state == "reached" || status.state == "failed"; }, pump, 90s));
  CHECK(status.state == "reached");
  // Judged on the simulator's truth: the world frame is the map's here.
  CHECK(std::hypot(truth.x_m - goal.x_m, truth.y_m - goal.y_m) < 0.35);

  procman.signal(SIGINT);
  REQUIRE(procman.waitFor(60s).value_or(-1) == 0);
  CHECK_FALSE(testing::deploymentLogs(dir).empty());
  // At the localizer's bounded rate (configs/localizer.yaml: map_period_s 5): one at each start
  // and one every 5 s, not one per scan.
  int logged_maps = 0;
  Utime first = 0, last = 0;
  for (const std::string& log : testing::deploymentLogs(dir)) {
    bus::LogReader reader(log);
    while (auto event = reader.next()) {
      if (first == 0) first = event->utime;
      last = event->utime;
      logged_maps += event->channel == "MAP" ? 1 : 0;
    }
  }
  INFO(logged_maps << " MAP messages in " << (last - first) / 1e6 << " s of log");
  CHECK(logged_maps >= 2);
  CHECK(logged_maps <= (last - first) / 5'000'000 + 3);
  std::filesystem::remove_all(dir);
}

}  // namespace cairn
