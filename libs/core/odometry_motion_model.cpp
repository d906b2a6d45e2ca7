#include "core/odometry_motion_model.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace cairn {
namespace {

// Floors keep the density finite when the robot stands still.
constexpr double kMinSigmaM = 1e-3;
constexpr double kMinSigmaRad = 1e-3;

}  // namespace

Pose2 OdometryMotionModel::meanIncrement(const Pose2& odometry_increment, double dt_s) const {
  if (options_.model != "tracked") return odometry_increment;
  const double yaw_rate = dt_s > 0 ? std::abs(odometry_increment.yaw()) / dt_s : 0.0;
  const double keep = std::max(0.0, 1.0 - options_.slip_base - options_.slip_per_yaw_rate * yaw_rate);
  return Pose2::exp(keep * odometry_increment.log());
}

Eigen::Vector3d OdometryMotionModel::sigmas(const Pose2& d) const {
  const double dx = std::abs(d.x()), dy = std::abs(d.y()), dyaw = std::abs(d.yaw());
  const double sxy = 0.3 * options_.translation_per_translation;
  return {std::max(kMinSigmaM, options_.translation_per_translation * dx + options_.translation_per_rotation * dyaw + sxy * dy),
          std::max(kMinSigmaM, options_.translation_per_translation * dy + options_.translation_per_rotation * dyaw + sxy * dx),
          std::max(kMinSigmaRad,
                   options_.rotation_per_rotation * dyaw + options_.rotation_per_translation * std::hypot(d.x(), d.y()))};
}

Pose2 OdometryMotionModel::sample(const Pose2& from, const Pose2& odometry_increment, double dt_s,
                                  std::mt19937_64& rng) const {
  const Pose2 mean = meanIncrement(odometry_increment, dt_s);
  const Eigen::Vector3d s = sigmas(mean);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double nx = normal(rng) * s.x();
  const double ny = normal(rng) * s.y();
  const double nyaw = normal(rng) * s.z();
  return from * Pose2(mean.x() + nx, mean.y() + ny, mean.yaw() + nyaw);
}

double OdometryMotionModel::logDensity(const Pose2& from, const Pose2& odometry_increment, double dt_s,
                                       const Pose2& to) const {
  const Pose2 mean = meanIncrement(odometry_increment, dt_s);
  const Eigen::Vector3d s = sigmas(mean);
  const Pose2 actual = from.between(to);
  const Eigen::Vector3d e((actual.x() - mean.x()) / s.x(), (actual.y() - mean.y()) / s.y(),
                          wrapAngle(actual.yaw() - mean.yaw()) / s.z());
  return -0.5 * e.squaredNorm() - std::log(s.x() * s.y() * s.z()) - 1.5 * std::log(2.0 * kPi);
}

double OdometryMotionModel::clearlyOffM(const Pose2& increment, double floor_m) const {
  const Eigen::Vector3d s = sigmas(increment);
  return std::max(floor_m, 3.0 * std::hypot(s.x(), s.y()));
}

}  // namespace cairn
