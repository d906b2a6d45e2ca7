#include "planning/potential_field_controller.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace cairn::planning {

PotentialFieldController::PotentialFieldController(const PotentialFieldOptions& options, const VelocityLimits& limits)
    : options_(options), limits_(limits), stuck_(options.stuck), rng_(static_cast<unsigned>(options.stuck.seed)) {}

Eigen::Vector2d PotentialFieldController::force(const ControlInput& input) const {
  const Pose2 T_base_map = input.T_map_base.inverse();
  const Eigen::Vector2d target_base = T_base_map * input.path->lookahead(options_.lookahead_m);
  const double target_distance = target_base.norm();
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (target_distance > 1e-9) f = options_.attraction_gain * target_base / target_distance;
  const double d0 = options_.influence_distance_m;
  // Goals near obstacles (Ge and Cui's GNRON): the repulsion fades with the distance
  // still to go within the approach distance, so the goal is the field's minimum even
  // next to a wall (the planner has checked that the goal itself is clear).
  const double near_goal = std::min(1.0, input.path->remaining() / options_.approach_distance_m);
  const auto repel = [&](const Eigen::Vector2d& obstacle_base, double gain) {
    const double d = obstacle_base.norm();
    if (d < 1e-3 || d > d0) return;
    f += near_goal * gain * (1.0 / d - 1.0 / d0) / (d * d) * (-obstacle_base / d);
  };
  for (const Eigen::Vector2d& o : input.obstacles_base) repel(o, options_.repulsion_gain);
  for (const Eigen::Vector2d& v : virtual_obstacles_map_) {
    const Eigen::Vector2d v_base = T_base_map * v;
    // A virtual obstacle is a disc: it repels from its rim.
    const double rim = v_base.norm() - options_.virtual_obstacle_radius_m;
    if (rim > 1e-3) repel(v_base * (rim / v_base.norm()), options_.repulsion_gain);
  }
  return f;
}

Twist PotentialFieldController::randomWalk(const ControlInput& input) const {
  Twist cmd = random_walk_;
  const double keep_m = 0.5 * options_.influence_distance_m;
  for (const Eigen::Vector2d& o : input.obstacles_base) {
    if (o.x() * cmd.vx_mps > 0.0 && o.norm() < keep_m) {  // in the half-plane it drives into
      cmd.vx_mps = 0.0;
      break;
    }
  }
  return cmd;
}

Twist PotentialFieldController::compute(const ControlInput& input) {
  if (input.t_s < random_walk_until_s_) return randomWalk(input);
  if (stuck_.update(input.t_s, input.path->remaining())) escape(input);
  if (input.t_s < random_walk_until_s_) return randomWalk(input);

  const Eigen::Vector2d f = force(input);
  const double heading = std::atan2(f.y(), f.x());
  Twist cmd;
  cmd.yaw_rate_radps = options_.heading_gain * heading;
  if (std::abs(heading) < options_.rotate_in_place_rad) {
    const double approach = std::min(1.0, (input.path->remaining() + 0.05) / options_.approach_distance_m);
    cmd.vx_mps = limits_.max_speed_mps * std::cos(heading) * approach * std::min(1.0, f.norm() / options_.attraction_gain);
  }
  return cmd;
}

void PotentialFieldController::escape(const ControlInput& input) {
  const int limit = options_.stuck.escalate_after;
  if (options_.stuck.escape != "replan" && limit > 0 && escapes_ >= limit) {
    replan_requested_ = true;  // the local escapes did not help: hand back to the global planner
    return;
  }
  ++escapes_;
  if (options_.stuck.escape == "random_walk") {
    std::uniform_real_distribution<double> turn(-limits_.max_yaw_rate_radps, limits_.max_yaw_rate_radps);
    // At a local minimum the obstacle is usually ahead: back away from it.
    const Eigen::Vector2d* nearest = nullptr;
    for (const Eigen::Vector2d& o : input.obstacles_base) {
      if (!nearest || o.squaredNorm() < nearest->squaredNorm()) nearest = &o;
    }
    const double direction = nearest && nearest->x() > 0.0 ? -1.0 : 1.0;
    random_walk_ = {direction * 0.3 * limits_.max_speed_mps, turn(rng_)};
    random_walk_until_s_ = input.t_s + options_.stuck.escape_duration_s;
  } else if (options_.stuck.escape == "virtual_obstacle") {
    // Raise the field where attraction and repulsion cancel: a disc whose rim is just
    // ahead of the robot, so the robot backs off and the minimum stays filled.
    const Eigen::Vector2d ahead(options_.virtual_obstacle_radius_m + 0.3, 0.0);
    virtual_obstacles_map_.push_back(input.T_map_base * ahead);
  } else {
    replan_requested_ = true;
  }
}

bool PotentialFieldController::takeReplanRequest() { return std::exchange(replan_requested_, false); }

void PotentialFieldController::reset() {
  stuck_.reset();
  virtual_obstacles_map_.clear();
  random_walk_until_s_ = -1.0;
  replan_requested_ = false;
  escapes_ = 0;
}

}  // namespace cairn::planning
