#include "sim/route.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace cairn::sim {

RouteFollower::RouteFollower(RouteOptions options) : options_(std::move(options)) {
  done_ = options_.waypoints_xy_m.size() < 2;
}

Eigen::Vector2d RouteFollower::waypoint(size_t i) const {
  const auto& w = options_.waypoints_xy_m[i % options_.waypoints_xy_m.size()];
  return {w[0], w[1]};
}

size_t RouteFollower::numSegments() const {
  const size_t n = options_.waypoints_xy_m.size();
  return options_.closed ? n : n - 1;
}

VelocityCommand RouteFollower::command(const Pose2& T_world_base) {
  if (done_) return {};
  const Eigen::Vector2d p = T_world_base.translation();
  // Advance to the next segment once the robot is within the lookahead of its end.
  while ((waypoint(segment_ + 1) - p).norm() < options_.lookahead_m) {
    if (++segment_ == numSegments()) {
      segment_ = 0;
      if (++lap_ == options_.laps) {
        done_ = true;
        return {};
      }
    }
  }
  // The lookahead point: where the circle around the robot leaves the current segment.
  const Eigen::Vector2d a = waypoint(segment_);
  const Eigen::Vector2d b = waypoint(segment_ + 1);
  const Eigen::Vector2d ab = b - a;
  const double t_proj = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  const double along = std::min(1.0, t_proj + options_.lookahead_m / std::max(ab.norm(), 1e-9));
  const Eigen::Vector2d target = a + along * ab;
  const Eigen::Vector2d target_base = T_world_base.inverse() * target;
  const double alpha = std::atan2(target_base.y(), target_base.x());
  // Slow down for sharp turns, turn in place when facing away.
  const double v = options_.speed_mps * std::max(0.0, std::cos(alpha));
  const double curvature = 2.0 * std::sin(alpha) / std::max(target_base.norm(), 1e-3);
  double yaw_rate = std::abs(alpha) > 1.2 ? std::copysign(options_.max_yaw_rate_radps, alpha) : v * curvature;
  yaw_rate = std::clamp(yaw_rate, -options_.max_yaw_rate_radps, options_.max_yaw_rate_radps);
  return {v, yaw_rate};
}

}  // namespace cairn::sim
