#include "localization/motion_model.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::localization {
namespace {

double gaussian(std::mt19937_64& rng, double variance) {
  if (variance <= 0.0) return 0.0;
  return std::normal_distribution<double>(0.0, std::sqrt(variance))(rng);
}

}  // namespace

Pose2 MotionModel::sample(const Pose2& T_map_base, const Pose2& T_odom_before, const Pose2& T_odom_after,
                          std::mt19937_64& rng) const {
  const double dx = T_odom_after.x() - T_odom_before.x();
  const double dy = T_odom_after.y() - T_odom_before.y();
  const double translation = std::hypot(dx, dy);
  // Below a centimetre the heading of the motion is noise: treat it as a pure rotation
  // (nav2 does the same), and a backward step as a forward one with the turn flipped.
  double rot1 = translation < 0.01 ? 0.0 : angleDiff(std::atan2(dy, dx), T_odom_before.yaw());
  const double total = angleDiff(T_odom_after.yaw(), T_odom_before.yaw());
  const bool backward = std::abs(rot1) > kPi / 2;
  double translation_signed = translation;
  if (backward) {
    rot1 = wrapAngle(rot1 + kPi);
    translation_signed = -translation;
  }
  const double rot2 = angleDiff(total, rot1);
  const auto& o = options_;
  const double r1 = std::min(std::abs(rot1), std::abs(wrapAngle(rot1 + kPi)));
  const double r2 = std::min(std::abs(rot2), std::abs(wrapAngle(rot2 + kPi)));
  const double t2 = translation * translation;
  const double rot1_hat = rot1 - gaussian(rng, o.alpha1 * r1 * r1 + o.alpha2 * t2);
  const double trans_hat = translation_signed - gaussian(rng, o.alpha3 * t2 + o.alpha4 * (r1 * r1 + r2 * r2));
  const double rot2_hat = rot2 - gaussian(rng, o.alpha1 * r2 * r2 + o.alpha2 * t2);
  double side = 0.0;
  if (o.model == "tracked") side = gaussian(rng, o.alpha5 * (t2 + r1 * r1 + r2 * r2));
  const double heading = T_map_base.yaw() + rot1_hat;
  const double x = T_map_base.x() + trans_hat * std::cos(heading) - side * std::sin(heading);
  const double y = T_map_base.y() + trans_hat * std::sin(heading) + side * std::cos(heading);
  return Pose2(x, y, heading + rot2_hat);
}

}  // namespace cairn::localization
