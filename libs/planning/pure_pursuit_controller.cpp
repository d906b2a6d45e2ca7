#include "planning/pure_pursuit_controller.h"

#include <algorithm>
#include <cmath>

namespace cairn::planning {

Twist PurePursuitController::compute(const ControlInput& input) {
  const PurePursuitOptions& o = options_;
  const double lookahead =
      std::clamp(std::abs(last_speed_mps_) * o.lookahead_time_s, o.min_lookahead_m, o.max_lookahead_m);
  const Eigen::Vector2d target = input.T_map_base.inverse() * input.path->lookahead(lookahead);
  const double heading = std::atan2(target.y(), target.x());
  Twist cmd;
  if (std::abs(heading) > o.rotate_in_place_rad) {
    cmd.yaw_rate_radps = o.rotate_gain * heading;
    last_speed_mps_ = 0.0;
    return cmd;
  }
  const double d2 = std::max(target.squaredNorm(), 1e-6);
  const double curvature = 2.0 * target.y() / d2;
  double speed = limits_.max_speed_mps;
  if (std::abs(curvature) > 1e-9 && 1.0 / std::abs(curvature) < o.min_turn_radius_m) {
    speed *= 1.0 / (std::abs(curvature) * o.min_turn_radius_m);
  }
  const double nearest = nearestObstacle(input.obstacles_base);
  if (nearest < o.obstacle_slowdown_m) speed *= std::max(0.2, nearest / o.obstacle_slowdown_m);
  const double remaining = std::max(input.path->remaining(), (input.path->goal() - input.T_map_base.translation()).norm());
  if (remaining < o.approach_distance_m) speed *= remaining / o.approach_distance_m;
  speed = std::max(speed, std::min(o.min_approach_speed_mps, limits_.max_speed_mps));
  cmd.vx_mps = speed;
  cmd.yaw_rate_radps = speed * curvature;
  last_speed_mps_ = speed;
  return cmd;
}

}  // namespace cairn::planning
