#include "planning/navigator.h"

#include <cmath>
#include <limits>

#include "core/angles.h"

#include "planning/test_grids.h"
#include "testing/catch.h"

namespace cairn::planning {
namespace {

NavigatorOptions testOptions() {
  NavigatorOptions options;
  options.global_planner.planner = "astar";
  return options;
}

// Drives a perfect unicycle with the navigator's commands for up to `seconds`.
Pose2 drive(Navigator& nav, Pose2 pose, double& t, double seconds) {
  const double dt = 0.05;
  for (double end = t + seconds; t < end; t += dt) {
    nav.setPose(pose, t);
    nav.setScan({}, t);
    const Twist cmd = nav.step(t);
    pose = pose * Pose2::exp({cmd.vx_mps * dt, 0.0, cmd.yaw_rate_radps * dt});
    if (!nav.status().active) break;
  }
  return pose;
}

// A navigator on the empty box with a goal at its far end, driven for `seconds`.
struct BoxRun {
  Navigator nav{testOptions()};
  double t = 0.0;
  Pose2 pose;
  explicit BoxRun(double seconds) {
    REQUIRE(nav.setMap(test::boxGrid()));
    REQUIRE(nav.setGoal({5.0, 2.0}, 0.1));
    pose = drive(nav, Pose2(1.0, 2.0, 0.0), t, seconds);
  }
};

}  // namespace

TEST_CASE("the navigator drives to a goal around a wall and reports it reached") {
  for (const std::string controller : {"potential_field", "pure_pursuit"}) {
    INFO(controller);
    NavigatorOptions options = testOptions();
    options.local_planner.controller = controller;
    Navigator nav(options);
    REQUIRE(nav.setMap(test::withWall(test::boxGrid(), 30, 0, 27)));
    REQUIRE(nav.setGoal({5.0, 1.0}, 0.15));
    double t = 0.0;
    const Pose2 end = drive(nav, Pose2(1.0, 1.0, 0.0), t, 60.0);
    CHECK(nav.status().state == "reached");
    CHECK((end.translation() - Eigen::Vector2d(5.0, 1.0)).norm() < 0.2);
    CHECK(nav.takePathChanged());
    CHECK(nav.step(t).vx_mps == 0.0);
  }
}

TEST_CASE("a goal with a heading is reached at the position and then turned to in place") {
  NavigatorOptions options = testOptions();
  Navigator nav(options);
  REQUIRE(nav.setMap(test::boxGrid()));
  REQUIRE(nav.setGoal({4.0, 2.0}, 0.15, M_PI / 2));
  double t = 0.0;
  const Pose2 end = drive(nav, Pose2(1.0, 2.0, 0.0), t, 60.0);
  CHECK(nav.status().state == "reached");
  CHECK(nav.status().reason == "at the goal and its heading");
  CHECK((end.translation() - Eigen::Vector2d(4.0, 2.0)).norm() < 0.25);
  CHECK(std::abs(wrapAngle(end.yaw() - M_PI / 2)) <= options.goal_yaw_tolerance_rad + 0.05);
  // A heading that is not a number is refused like any other bad goal.
  CHECK_FALSE(nav.setGoal({4.0, 2.0}, 0.15, std::nan("")));
  CHECK(nav.status().plan_status == "invalid_input");
}

// A ring of eight sonars (25 degree cones on a 0.2 m ring) in front of a pane at x = glass_x.
std::vector<SonarEcho> paneEchoes(const Pose2& T_map_base, double glass_x) {
  std::vector<SonarEcho> echoes;
  const double half = 12.5 * M_PI / 180.0;
  for (int i = 0; i < 8; ++i) {
    const double a = 2.0 * M_PI * i / 8;
    const Eigen::Vector2d p_base(0.2 * std::cos(a), 0.2 * std::sin(a));
    const double sensor_x = (T_map_base * p_base).x();
    // The ray of the cone most nearly along +x in the map frame.
    const double w = wrapAngle(T_map_base.yaw() + a);
    const double best = std::abs(w) <= half ? 0.0 : std::abs(w) - half;
    const double range = best < M_PI / 2 ? (glass_x - sensor_x) / std::cos(best) : std::numeric_limits<double>::infinity();
    echoes.push_back({p_base, a, 2.0 * half, range <= 5.0 ? range : std::numeric_limits<double>::infinity()});
  }
  return echoes;
}

TEST_CASE("a pane only the sonar sees stops the robot short of it, and the lidar's walls do not") {
  Navigator nav(testOptions());
  REQUIRE(nav.setMap(test::boxGrid()));
  REQUIRE(nav.setGoal({5.0, 2.0}, 0.1));
  const double glass_x = 3.0;  // across the box; the map and the scan do not have it
  Pose2 pose(1.0, 2.0, 0.0);
  const double dt = 0.05;
  bool reason_seen = false;
  for (double t = 0.0; t < 30.0; t += dt) {
    nav.setPose(pose, t);
    nav.setScan({}, t);
    nav.setSonar(paneEchoes(pose, glass_x), t);
    const Twist cmd = nav.step(t);
    reason_seen = reason_seen || nav.status().reason.rfind("sonar:", 0) == 0;
    pose = pose * Pose2::exp({cmd.vx_mps * dt, 0.0, cmd.yaw_rate_radps * dt});
    REQUIRE(pose.translation().x() + 0.2 < glass_x);  // the robot's edge never reaches the pane
  }
  CHECK(reason_seen);
  CHECK(pose.translation().x() < glass_x - 0.2 - 0.2);  // stopped about the stop distance short
}

TEST_CASE("the navigator rejects bad goals and stops") {
  Navigator nav(testOptions());
  CHECK_FALSE(nav.setGoal({1.0, 1.0}, 0.1));
  CHECK(nav.status().plan_status == "no_map");
  REQUIRE(nav.setMap(test::boxGrid()));
  CHECK_FALSE(nav.setGoal({50.0, 1.0}, 0.1));
  CHECK(nav.status().plan_status == "goal_outside_map");
  CHECK_FALSE(nav.setGoal({0.05, 1.0}, 0.1));
  CHECK(nav.status().plan_status == "goal_in_collision");
  CHECK_FALSE(nav.setGoal({std::nan(""), 1.0}, 0.1));
  CHECK(nav.status().plan_status == "invalid_input");
  CHECK_FALSE(nav.setGoal({5.0, 2.0}, -0.5));  // a negative tolerance
  CHECK(nav.status().plan_status == "invalid_input");
  CHECK(nav.status().state == "rejected");
  CHECK(nav.status().goals_rejected == 5);
  // A bad goal also cancels the one being followed.
  REQUIRE(nav.setGoal({5.0, 2.0}, 0.1));
  CHECK_FALSE(nav.setGoal({-3.0, 1.0}, 0.1));
  nav.setPose(Pose2(1.0, 2.0, 0.0), 0.0);
  nav.setScan({}, 0.0);
  const Twist cmd = nav.step(0.0);
  CHECK(cmd.vx_mps == 0.0);
  CHECK_FALSE(nav.status().active);
}

TEST_CASE("the navigator rejects an inconsistent map and drops its goal on an empty one") {
  Navigator nav(testOptions());
  REQUIRE(nav.setMap(test::boxGrid()));
  OccupancyGrid broken = test::boxGrid();
  broken.cells.pop_back();
  CHECK_FALSE(nav.setMap(broken));
  CHECK(nav.status().maps_rejected == 1);
  REQUIRE(nav.setGoal({5.0, 2.0}, 0.1));  // the old map is still there
  CHECK(nav.setMap(OccupancyGrid{}));
  CHECK(nav.status().state == "no_map");
  CHECK_FALSE(nav.status().active);
  nav.setPose(Pose2(1.0, 2.0, 0.0), 0.0);
  CHECK(nav.step(0.0).vx_mps == 0.0);
}

TEST_CASE("a map that changes under the path makes the navigator replan, and stop when no path is left") {
  BoxRun run(1.0);
  auto& [nav, t, pose] = run;
  REQUIRE(nav.status().state == "following");
  const int replans = nav.status().replans;
  // A new map with a wall across the room arrives while the robot follows the old path.
  REQUIRE(nav.setMap(test::withWall(test::boxGrid(), 40, 0, 39)));
  CHECK(nav.path().empty());  // the old path is not followed on the new map
  pose = drive(nav, pose, t, 0.1);
  CHECK(nav.status().replans == replans + 1);
  CHECK(nav.status().reason == "map changed: no_path");
  CHECK(nav.status().state == "no_path");
  CHECK(nav.status().stopped);
  CHECK(nav.status().active);  // it keeps trying
  // The wall opens again: the retry finds a path.
  REQUIRE(nav.setMap(test::withWall(test::boxGrid(), 40, 0, 25)));
  drive(nav, pose, t, 60.0);
  CHECK(nav.status().state == "reached");
}

TEST_CASE("the watchdog stops the robot when the pose or the scan goes stale") {
  Navigator nav(testOptions());
  REQUIRE(nav.setMap(test::boxGrid()));
  REQUIRE(nav.setGoal({5.0, 2.0}, 0.1));
  nav.step(0.0);
  CHECK(nav.status().reason == "no pose yet");
  double t = 0.0;
  drive(nav, Pose2(1.0, 2.0, 0.0), t, 1.0);
  nav.setScan({}, t);
  CHECK(nav.step(t + 0.3).vx_mps > 0.0);
  CHECK(nav.step(t + 1.0).vx_mps == 0.0);
  CHECK(nav.status().state == "stale_input");
  CHECK(nav.status().reason == "pose stale");
  nav.setPose(Pose2(1.0, 2.0, 0.0), t + 1.0);
  CHECK(nav.step(t + 1.0).vx_mps == 0.0);
  CHECK(nav.status().reason == "scan stale");
}

TEST_CASE("an obstacle in the live scan across the path triggers a replan around it") {
  BoxRun run(0.5);
  auto& [nav, t, pose] = run;
  const int replans = nav.status().replans;
  nav.setPose(pose, t);
  nav.setScan({{1.0, 0.0}, {1.0, 0.05}, {1.0, -0.05}}, t);  // a post 1 m ahead
  nav.step(t);
  CHECK(nav.status().replans == replans + 1);
  CHECK(nav.status().reason == "path blocked");
  CHECK(nav.status().state == "following");
}

}  // namespace cairn::planning

namespace cairn::planning {
namespace {

// Points every 2 cm along a polyline.
std::vector<Eigen::Vector2d> sampled(const std::vector<Eigen::Vector2d>& corners) {
  std::vector<Eigen::Vector2d> points;
  for (size_t i = 1; i < corners.size(); ++i) {
    const Eigen::Vector2d d = corners[i] - corners[i - 1];
    const int n = static_cast<int>(std::ceil(d.norm() / 0.02));
    for (int k = 0; k <= n; ++k) points.push_back(corners[i - 1] + d * (static_cast<double>(k) / n));
  }
  return points;
}

struct TrapRun {
  std::string state;
  int replans = 0;
  double min_clearance_m = 1e9;  // robot centre to the nearest obstacle point
  double t_s = 0.0;
  Pose2 end;
};

// A 12 x 8 m room whose map knows only its walls; the lidar also sees `obstacle`, right
// across the straight line from the start (1, 4) to the goal (10, 4). Only being stuck
// may make the navigator replan (no periodic, deviation or blocked-path replanning), so
// whatever gets the robot out is the local controller's escape.
struct World {
  OccupancyGrid map = test::boxGrid(120, 80);
  std::vector<Eigen::Vector2d> seen;  // what the lidar sees (map walls included or not)
  Pose2 start{1.0, 4.0, 0.0};
  Eigen::Vector2d goal{10.0, 4.0};
};

TrapRun drive(const NavigatorOptions& options, const World& world, double seconds) {
  Navigator nav(options);
  REQUIRE(nav.setMap(world.map));
  REQUIRE(nav.setGoal(world.goal, 0.15));
  const std::vector<Eigen::Vector2d>& obstacle = world.seen;
  TrapRun run;
  Pose2 pose = world.start;
  const double dt = 0.05;
  for (; run.t_s < seconds && nav.status().active; run.t_s += dt) {
    std::vector<Eigen::Vector2d> scan;
    const Pose2 T_base_map = pose.inverse();
    for (const Eigen::Vector2d& p : obstacle) {
      run.min_clearance_m = std::min(run.min_clearance_m, (p - pose.translation()).norm());
      if ((p - pose.translation()).norm() < 4.0) scan.push_back(T_base_map * p);
    }
    nav.setPose(pose, run.t_s);
    nav.setScan(scan, run.t_s);
    const Twist cmd = nav.step(run.t_s);
    pose = pose * Pose2::exp({cmd.vx_mps * dt, 0.0, cmd.yaw_rate_radps * dt});
  }
  run.state = nav.status().state;
  run.replans = nav.status().replans;
  run.end = pose;
  return run;
}

TrapRun driveIntoTrap(const std::string& escape, const std::vector<Eigen::Vector2d>& obstacle, double seconds) {
  NavigatorOptions options = testOptions();
  options.local_planner.potential_field.stuck.escape = escape;
  options.replan.period_s = 0.0;
  options.replan.deviation_m = 100.0;
  options.replan.blocked_horizon_m = 0.0;
  World world;
  world.seen = obstacle;
  return drive(options, world, seconds);
}

// The inner faces of boxGrid(120, 80)'s border walls, as the lidar sees them.
std::vector<Eigen::Vector2d> boxWalls() {
  return sampled({{0.1, 0.1}, {11.9, 0.1}, {11.9, 7.9}, {0.1, 7.9}, {0.1, 0.1}});
}

}  // namespace

TEST_CASE("every escape gets the potential field out of a cup it cannot see on the map, to the goal") {
  // Random walks and virtual obstacles alone do not get out of this cup (they leave the
  // robot behind it or inside it); after escalate_after of them the global planner,
  // which sees the cup in the live scan, takes over.
  // A cup 1.6 m wide and 0.8 m deep, open towards the robot: attraction and repulsion
  // cancel at its bottom.
  const auto cup = sampled({{4.2, 3.2}, {5.0, 3.2}, {5.0, 4.8}, {4.2, 4.8}});
  for (const std::string escape : {"replan", "virtual_obstacle", "random_walk"}) {
    INFO(escape);
    const TrapRun run = driveIntoTrap(escape, cup, 240.0);
    INFO("state " << run.state << " after " << run.t_s << " s at " << run.end.x() << ", " << run.end.y() << "; "
                  << run.replans << " plans, clearance " << run.min_clearance_m << " m");
    CHECK(run.state == "reached");
    CHECK(run.replans >= 2);  // the straight first path led into the cup
    CHECK(run.min_clearance_m > 0.2);  // the robot's radius: never touched it
  }
}

TEST_CASE("the potential field reaches a goal close to a wall and passes a narrow door without oscillating") {
  for (const std::string controller : {"potential_field", "pure_pursuit"}) {
    INFO(controller);
    NavigatorOptions options = testOptions();
    options.local_planner.controller = controller;
    {
      // A goal 0.3 m from the wall: repulsion pushes back against the attraction.
      World world;
      world.seen = boxWalls();
      world.goal = {10.0, 0.4};
      const TrapRun run = drive(options, world, 120.0);
      INFO("state " << run.state << " after " << run.t_s << " s at " << run.end.x() << ", " << run.end.y());
      CHECK(run.state == "reached");
      CHECK(run.min_clearance_m > 0.2);
    }
    {
      // A wall across the room at x = 6 m with a door 0.9 m wide: both door posts repel.
      World world;
      world.map = test::withWall(test::withWall(test::boxGrid(120, 80), 60, 0, 35), 60, 45, 79);
      world.seen = boxWalls();
      for (const auto& p : sampled({{5.95, 0.1}, {5.95, 3.55}, {6.05, 3.55}, {6.05, 0.1}})) world.seen.push_back(p);
      for (const auto& p : sampled({{5.95, 7.9}, {5.95, 4.45}, {6.05, 4.45}, {6.05, 7.9}})) world.seen.push_back(p);
      world.start = Pose2(1.0, 1.5, 0.0);
      world.goal = {10.0, 6.5};
      const TrapRun run = drive(options, world, 120.0);
      INFO("state " << run.state << " after " << run.t_s << " s at " << run.end.x() << ", " << run.end.y() << ", "
                    << run.replans << " plans");
      CHECK(run.state == "reached");
      CHECK(run.min_clearance_m > 0.2);
      CHECK(run.t_s < 60.0);  // about 13 m at up to 0.5 m/s: no dithering in the door
    }
  }
}

TEST_CASE("an obstacle that comes within the robot's radius makes it back off, replan and go on") {
  // Someone steps right in front of the robot, 0.12 m from its centre, and stays.
  World world;
  world.seen = sampled({{1.12, 3.6}, {1.12, 4.4}});
  NavigatorOptions options = testOptions();
  const TrapRun run = drive(options, world, 120.0);
  INFO("state " << run.state << " after " << run.t_s << " s at " << run.end.x() << ", " << run.end.y() << ", "
                << run.replans << " plans");
  CHECK(run.state == "reached");
  CHECK(run.replans >= 2);  // the first plans fail: start in collision
  // Without backing off the robot would stay where no plan can start.
  World stay = world;
  NavigatorOptions no_scan = options;
  Navigator nav(no_scan);
  REQUIRE(nav.setMap(stay.map));
  REQUIRE(nav.setGoal(stay.goal, 0.15));
  std::vector<Eigen::Vector2d> scan;
  for (const auto& p : stay.seen) scan.push_back(stay.start.inverse() * p);
  nav.setPose(stay.start, 0.0);
  nav.setScan(scan, 0.0);
  nav.step(0.0);
  CHECK(nav.status().plan_status == "start_in_collision");
  CHECK(nav.status().state == "no_path");
  nav.setPose(stay.start, 0.1);
  nav.setScan(scan, 0.1);
  CHECK(nav.step(0.1).vx_mps < 0.0);  // backs away from the obstacle ahead
}

TEST_CASE("navigator options built in code with an out-of-range value get options::Error") {
  NavigatorOptions options = testOptions();
  options.replan.deviation_m = 0.0;
  CHECK_THROWS_MATCHES(Navigator(options), options::Error,
                       Catch::Matchers::Message("navigator options: replan.deviation_m: value 0 is out of range [0.01, 100]"));
  options = testOptions();
  options.local_planner.controller = "dwa";
  CHECK_THROWS_AS(makeLocalController(options.local_planner), options::Error);
  options = testOptions();
  options.global_planner.planner = "prm";
  CHECK_THROWS_AS(makeGlobalPlanner(options.global_planner), options::Error);
}

}  // namespace cairn::planning
