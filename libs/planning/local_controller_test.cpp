#include "planning/local_controller.h"

#include "planning/potential_field_controller.h"
#include "planning/pure_pursuit_controller.h"
#include "testing/catch.h"

namespace cairn::planning {
namespace {

ControlInput inputAt(const Pose2& pose, const PathTracker& path, std::vector<Eigen::Vector2d> obstacles = {}, double t = 0.0) {
  ControlInput input;
  input.t_s = t;
  input.T_map_base = pose;
  input.path = &path;
  input.obstacles_base = std::move(obstacles);
  return input;
}

}  // namespace

TEST_CASE("both controllers drive along a straight path and turn towards one to the left") {
  PathTracker straight({{0.0, 0.0}, {5.0, 0.0}});
  straight.update({0.0, 0.0});
  PathTracker left({{0.0, 0.0}, {0.3, 0.0}, {0.3, 5.0}});
  left.update({0.0, 0.0});
  LocalControllerOptions options;
  for (const std::string name : {"potential_field", "pure_pursuit"}) {
    INFO(name);
    options.controller = name;
    auto controller = makeLocalController(options);
    const Twist ahead = controller->compute(inputAt(Pose2(), straight));
    CHECK(ahead.vx_mps > 0.3);
    CHECK(std::abs(ahead.yaw_rate_radps) < 1e-6);
    CHECK(controller->compute(inputAt(Pose2(), left)).yaw_rate_radps > 0.1);
    // Facing away from the path: turn on the spot.
    const Twist behind = controller->compute(inputAt(Pose2(0.0, 0.0, 3.0), straight));
    CHECK(behind.vx_mps == 0.0);
    CHECK(std::abs(behind.yaw_rate_radps) > 0.1);
  }
}

TEST_CASE("the potential field pushes away from a near obstacle and ignores far ones") {
  PathTracker straight({{0.0, 0.0}, {5.0, 0.0}});
  straight.update({0.0, 0.0});
  PotentialFieldController apf(PotentialFieldOptions{}, VelocityLimits{});
  const Eigen::Vector2d free = apf.force(inputAt(Pose2(), straight));
  CHECK(free.isApprox(Eigen::Vector2d(1.0, 0.0)));
  const Eigen::Vector2d near = apf.force(inputAt(Pose2(), straight, {{0.0, 0.3}}));
  CHECK(near.y() < -0.1);  // obstacle on the left pushes right
  CHECK(apf.force(inputAt(Pose2(), straight, {{0.0, 2.0}})).isApprox(free));
  CHECK(apf.compute(inputAt(Pose2(), straight, {{0.0, 0.3}})).yaw_rate_radps < 0.0);
}

TEST_CASE("the potential field detects a local minimum and escapes as configured") {
  // A wall straight ahead balances the attraction: the robot cannot progress.
  PathTracker straight({{0.0, 0.0}, {5.0, 0.0}});
  straight.update({0.0, 0.0});
  const std::vector<Eigen::Vector2d> wall{{0.25, 0.0}};
  for (const std::string escape : {"random_walk", "virtual_obstacle", "replan"}) {
    INFO(escape);
    PotentialFieldOptions options;
    options.stuck.escape = escape;
    PotentialFieldController apf(options, VelocityLimits{});
    Twist cmd;
    for (double t = 0.0; t <= options.stuck.window_s + 0.2; t += 0.1) cmd = apf.compute(inputAt(Pose2(), straight, wall, t));
    if (escape == "random_walk") {
      CHECK(cmd.vx_mps < 0.0);  // backs away from the wall ahead
      CHECK(std::abs(cmd.yaw_rate_radps) > 0.0);
    } else if (escape == "virtual_obstacle") {
      CHECK(apf.virtualObstacles() == 1);
      CHECK_FALSE(apf.takeReplanRequest());
    } else {
      CHECK(apf.takeReplanRequest());
      CHECK_FALSE(apf.takeReplanRequest());  // once
    }
  }
}

TEST_CASE("local escapes that do not help hand back to the global planner") {
  PathTracker straight({{0.0, 0.0}, {5.0, 0.0}});
  straight.update({0.0, 0.0});
  const std::vector<Eigen::Vector2d> wall{{0.25, 0.0}};
  for (const std::string escape : {"random_walk", "virtual_obstacle"}) {
    INFO(escape);
    PotentialFieldOptions options;
    options.stuck.escape = escape;
    options.stuck.escalate_after = 2;
    PotentialFieldController apf(options, VelocityLimits{});
    // The robot is held in place: every window ends stuck.
    int requests = 0;
    double first_request_s = -1.0;
    const double end = 3 * options.stuck.window_s + 2 * options.stuck.escape_duration_s + 0.5;
    for (double t = 0.0; t <= end; t += 0.1) {
      apf.compute(inputAt(Pose2(), straight, wall, t));
      if (apf.takeReplanRequest()) {
        ++requests;
        if (first_request_s < 0.0) first_request_s = t;
      }
    }
    CHECK(requests == 1);
    CHECK(first_request_s > 3 * options.stuck.window_s - 0.5);  // after two local escapes
    apf.reset();  // a new path: local escapes again
    for (double t = 100.0; t <= 100.0 + options.stuck.window_s + 0.2; t += 0.1) apf.compute(inputAt(Pose2(), straight, wall, t));
    CHECK_FALSE(apf.takeReplanRequest());
  }
}

TEST_CASE("a random walk never drives into an obstacle in its direction of travel") {
  PathTracker straight({{0.0, 0.0}, {5.0, 0.0}});
  straight.update({0.0, 0.0});
  PotentialFieldOptions options;
  options.stuck.escape = "random_walk";
  PotentialFieldController apf(options, VelocityLimits{});
  // A wall ahead makes it stuck, then backing off meets a post 0.2 m behind.
  const std::vector<Eigen::Vector2d> wall{{0.25, 0.0}};
  Twist cmd;
  for (double t = 0.0; t <= options.stuck.window_s + 0.2; t += 0.1) cmd = apf.compute(inputAt(Pose2(), straight, wall, t));
  REQUIRE(cmd.vx_mps < 0.0);
  cmd = apf.compute(inputAt(Pose2(), straight, {{0.25, 0.0}, {-0.2, 0.05}}, options.stuck.window_s + 0.3));
  CHECK(cmd.vx_mps == 0.0);
  CHECK(cmd.yaw_rate_radps != 0.0);  // it still turns
}

TEST_CASE("regulated pure pursuit slows on tight turns, near obstacles and near the goal") {
  PurePursuitController pp(PurePursuitOptions{}, VelocityLimits{});
  PathTracker straight({{0.0, 0.0}, {5.0, 0.0}});
  straight.update({0.0, 0.0});
  const double cruise = pp.compute(inputAt(Pose2(), straight)).vx_mps;
  CHECK(cruise == Approx(0.5));
  CHECK(pp.compute(inputAt(Pose2(), straight, {{0.0, 0.2}})).vx_mps < 0.5 * cruise);
  PathTracker arc({{0.0, 0.0}, {0.1, 0.0}, {0.25, 0.2}, {0.3, 3.0}});
  arc.update({0.0, 0.0});
  CHECK(pp.compute(inputAt(Pose2(), arc)).vx_mps < cruise);
  PathTracker shortPath({{0.0, 0.0}, {0.1, 0.0}});
  shortPath.update({0.0, 0.0});
  const double approach = pp.compute(inputAt(Pose2(), shortPath)).vx_mps;
  CHECK(approach < 0.2);
  CHECK(approach >= 0.05);
}

}  // namespace cairn::planning
