#include "planning/sonar_guard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "core/options_check.h"

namespace cairn::planning {

SonarGuard::SonarGuard(const SonarGuardOptions& options, double robot_radius_m)
    : options_(options::checked(options, "sonar guard")), robot_radius_m_(robot_radius_m) {}

void SonarGuard::setEchoes(std::vector<SonarEcho> echoes, double t_s) {
  echoes_ = std::move(echoes);
  t_s_ = t_s;
}

std::vector<Eigen::Vector2d> SonarGuard::unseen(const std::vector<Eigen::Vector2d>& scan_base, double t_s) const {
  std::vector<Eigen::Vector2d> out;
  if (!options_.enabled || t_s - t_s_ > options_.timeout_s) return out;
  for (const SonarEcho& e : echoes_) {
    if (!std::isfinite(e.range_m) || e.range_m < 0.0) continue;
    const double half = 0.5 * e.fov_rad;
    const bool explained = std::any_of(scan_base.begin(), scan_base.end(), [&](const Eigen::Vector2d& q) {
      const Eigen::Vector2d d = q - e.p_base_sensor;
      return d.norm() <= e.range_m + options_.lidar_margin_m &&
             std::abs(wrapAngle(std::atan2(d.y(), d.x()) - e.angle_rad)) <= half;
    });
    if (!explained) out.push_back(e.p_base_sensor + e.range_m * Eigen::Vector2d(std::cos(e.angle_rad), std::sin(e.angle_rad)));
  }
  return out;
}

Twist SonarGuard::limit(const Twist& cmd, const std::vector<Eigen::Vector2d>& unseen_base, std::string* reason) const {
  if (cmd.vx_mps == 0.0 || unseen_base.empty()) return cmd;
  const double direction = cmd.vx_mps > 0.0 ? 1.0 : -1.0;
  double gap = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : unseen_base) {
    const double ahead = direction * p.x();
    if (ahead <= 0.0 || std::abs(p.y()) > robot_radius_m_ + options_.corridor_margin_m) continue;
    gap = std::min(gap, ahead - robot_radius_m_);
  }
  if (!std::isfinite(gap) || gap >= options_.slow_distance_m) return cmd;
  const double span = options_.slow_distance_m - options_.stop_distance_m;
  const double scale = span <= 0.0 ? 0.0 : std::clamp((gap - options_.stop_distance_m) / span, 0.0, 1.0);
  if (reason) {
    char text[96];
    std::snprintf(text, sizeof text, "sonar: an obstacle the lidar does not see %.1f m %s", std::max(0.0, gap),
                  direction > 0.0 ? "ahead" : "behind");
    *reason = text;
  }
  return Twist{cmd.vx_mps * scale, cmd.yaw_rate_radps};
}

}  // namespace cairn::planning
