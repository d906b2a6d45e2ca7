// cairn-bench-seed002-arrival: seed 002's deviation at the goal, with SLAM in the loop.
// The default deployment (configs/procman/sim.yaml under cairn-procman: the simulator in
// commanded mode, the feature extractor, fusion, the mapper, the planner on the mapper's
// POSE_MAP, the mux, the logger, the dashboard) with the simulator's and the planner's
// configs given, on its own LCM port (?ttl=0). Goals are given in the simulator's world
// frame and sent in the map frame (the mapper's frame is the robot's pose when it started,
// read from GROUND_TRUTH and POSE_MAP while the robot stands still), one after the other,
// each with its tolerance (0: the planner's default). Per goal: the planner's outcome and,
// when it reports the goal reached, the distance from the simulator's GROUND_TRUTH to the
// goal (the arrival error), the mapper's pose error there, and the distance once the
// robot has come to rest. JSON in --out.

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bus/lcm_bus.h"
#include "cairn/goal_t.hpp"
#include "cairn/planner_status_t.hpp"
#include "cairn/pose2_stamped_t.hpp"
#include "core/time.h"
#include "deployment/navigation_watch.h"
#include "deployment/sim_deployment.h"
#include "support/process.h"

namespace cairn::bench {
namespace {

using namespace std::chrono_literals;

struct Xy {
  double x = 0.0, y = 0.0;
};
struct Se2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
  Xy apply(Xy p) const {
    return {x + std::cos(yaw) * p.x - std::sin(yaw) * p.y, y + std::sin(yaw) * p.x + std::cos(yaw) * p.y};
  }
  Se2 inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {-c * x - s * y, s * x - c * y, -yaw};
  }
  Se2 operator*(const Se2& o) const {
    const Xy p = apply({o.x, o.y});
    return {p.x, p.y, yaw + o.yaw};
  }
};
Se2 fromMsg(const pose2_stamped_t& m) { return {m.x_m, m.y_m, m.yaw_rad}; }
double dist(Xy a, Xy b) { return std::hypot(a.x - b.x, a.y - b.y); }

struct Options {
  std::string sim_config, planner_config, out;
  std::vector<std::string> goals;  // "x,y" in the world frame
  std::vector<double> tolerances{0.0};  // per goal, in turn
  double speed_mps = 0.5;          // for the per-goal deadline only
  double rest_s = 1.5;
};

std::vector<Xy> parseGoals(const std::vector<std::string>& texts) {
  std::vector<Xy> goals;
  for (const std::string& t : texts) {
    Xy g;
    char comma = 0;
    std::istringstream in(t);
    if (!(in >> g.x >> comma >> g.y) || comma != ',') throw std::runtime_error("--goals: '" + t + "' is not x,y");
    goals.push_back(g);
  }
  return goals;
}

int run(const Options& o) {
  const std::vector<Xy> goals = parseGoals(o.goals);
  const std::string dir = std::filesystem::absolute(o.out).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/logs");
  const std::string file = testing::deploymentForTest(
      testing::sourceDir() + "/configs/procman/sim.yaml", dir, 0,
      {{"cairn-sim --config \\S+", "cairn-sim --config " + o.sim_config},
       {"cairn-planner --config \\S+", "cairn-planner --config " + o.planner_config}});
  const testing::DeploymentRun run = testing::upDeployment(file, dir, 0, "seed002-arrival-token");
  bus::LcmBus bus(run.url);
  testing::NavigationWatch watch(bus);
  std::deque<pose2_stamped_t> truths;  // the last second of GROUND_TRUTH
  bus.subscribe<pose2_stamped_t>("GROUND_TRUTH", [&](const pose2_stamped_t& m) {
    truths.push_back(m);
    while (truths.size() > 100) truths.pop_front();
  });
  const auto truthAt = [&](Utime utime) {
    pose2_stamped_t best = watch.truth;
    for (const pose2_stamped_t& t : truths) {
      if (std::llabs(t.utime - utime) < std::llabs(best.utime - utime)) best = t;
    }
    return best;
  };
  const auto pump = [&] { watch.pump(); };
  nlohmann::json result = {{"sim_config", o.sim_config}, {"planner_config", o.planner_config}, {"goals", nlohmann::json::array()}};
  const auto finish = [&](int code) {
    run.procman->signal(SIGINT);
    run.procman->waitFor(60s);
    std::ofstream(dir + "/arrival.json") << result.dump(2) << "\n";
    return code;
  };
  if (!testing::waitUntil([&] { return watch.started(); }, pump, 120s)) {
    std::fprintf(stderr, "arrival: the deployment did not start (see %s/procman.log)\n", dir.c_str());
    result["error"] = "not started";
    return finish(1);
  }
  // The robot stands still: the map frame in the world is the truth composed with the
  // inverse of the mapper's pose at the same moment.
  testing::waitUntil([&] { return false; }, pump, 2s);
  const Se2 T_world_map = fromMsg(truthAt(watch.pose_map.utime)) * fromMsg(watch.pose_map).inverse();
  const Se2 T_map_world = T_world_map.inverse();
  result["T_world_map"] = {T_world_map.x, T_world_map.y, T_world_map.yaw};
  Xy from{watch.truth.x_m, watch.truth.y_m};
  for (size_t i = 0; i < goals.size(); ++i) {
    const Xy goal_world = goals[i];
    const Xy goal_map = T_map_world.apply(goal_world);
    goal_t goal{};
    goal.frame_id = "map";
    goal.x_m = goal_map.x;
    goal.y_m = goal_map.y;
    goal.has_yaw = false;
    goal.tolerance_m = o.tolerances[i % o.tolerances.size()];
    nlohmann::json row = {{"index", i}, {"goal_world", {goal_world.x, goal_world.y}}, {"tolerance_m", goal.tolerance_m}};
    const Utime sent = wallUtime();
    if (!watch.sendGoal(goal, 30s)) {
      row["outcome"] = "refused: " + watch.status.state + " (" + watch.status.reason + ")";
      result["goals"].push_back(row);
      continue;
    }
    // Three times the straight-line time at the speed, plus turning and replanning.
    const auto deadline = std::chrono::milliseconds(static_cast<int64_t>(1e3 * (30.0 + 3.0 * dist(from, goal_world) / o.speed_mps)));
    const bool ended = testing::waitUntil([&] { return !watch.status.active; }, pump, deadline);
    const planner_status_t status = watch.status;
    row["outcome"] = ended ? status.state : "timeout";
    row["reason"] = status.reason;
    row["time_s"] = (wallUtime() - sent) / 1e6;
    const pose2_stamped_t truth = truthAt(status.utime);
    const Xy at{truth.x_m, truth.y_m};
    const Xy mapped = T_world_map.apply({watch.pose_map.x_m, watch.pose_map.y_m});
    row["truth_at_end"] = {at.x, at.y};
    row["truth_stamp_gap_s"] = (truth.utime - status.utime) / 1e6;
    row["arrival_error_m"] = dist(at, goal_world);
    row["planner_distance_to_goal_m"] = status.distance_to_goal_m;
    const pose2_stamped_t truth_of_pose = truthAt(watch.pose_map.utime);
    row["slam_error_m"] = dist(mapped, {truth_of_pose.x_m, truth_of_pose.y_m});  // at the mapper's stamp
    row["pose_age_s"] = (wallUtime() - watch.pose_map.utime) / 1e6;             // how old the planner's pose is
    // At rest: where the robot stopped after the planner's last command.
    testing::waitUntil([&] { return false; }, pump, std::chrono::milliseconds(static_cast<int64_t>(1e3 * o.rest_s)));
    row["rest_error_m"] = dist({watch.truth.x_m, watch.truth.y_m}, goal_world);
    from = {watch.truth.x_m, watch.truth.y_m};
    std::printf("goal %zu (%.2f, %.2f) tol %.2f: %s in %.1f s, arrival error %.3f m (at rest %.3f m), SLAM error %.3f m\n", i,
                goal_world.x, goal_world.y, goal.tolerance_m, row["outcome"].get<std::string>().c_str(), row["time_s"].get<double>(),
                row["arrival_error_m"].get<double>(), row["rest_error_m"].get<double>(), row["slam_error_m"].get<double>());
    std::fflush(stdout);
    result["goals"].push_back(row);
  }
  return finish(0);
}

}  // namespace
}  // namespace cairn::bench

int main(int argc, char** argv) {
  cairn::bench::Options o;
  CLI::App app{"seed 002's arrival error at the goal, the default deployment with SLAM in the loop"};
  app.add_option("--sim-config", o.sim_config, "cairn-sim config (commanded mode)")->required()->check(CLI::ExistingFile);
  app.add_option("--planner-config", o.planner_config, "cairn-planner config")->required()->check(CLI::ExistingFile);
  app.add_option("--goals", o.goals, "goals x,y in the world frame, in order")->required();
  app.add_option("--tolerances", o.tolerances, "goal tolerances (m) in turn, 0: the planner's default");
  app.add_option("--speed", o.speed_mps, "the planner's max speed (m/s), for the deadlines")->check(CLI::PositiveNumber);
  app.add_option("--out", o.out, "folder for the deployment, its logs and arrival.json")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    return cairn::bench::run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arrival: %s\n", e.what());
    return 1;
  }
}
