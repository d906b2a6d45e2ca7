#pragma once

// Wheel odometry of a robot driven along known poses, with the errors real odometry
// has: a scale error (wheel radius), a yaw drift per metre (track width) and random
// noise growing with the distance and the turn, drawn from a seed. It starts at the
// origin of its own odom frame, so T_map_odom is the robot's first true pose.

#include <cstdint>
#include <optional>
#include <random>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn::markers {

struct OdometryNoise {
  double scale_error = 0.0;          // distances come out (1 + this) times the true ones
  double yaw_drift_rad_per_m = 0.0;  // systematic heading error per metre driven
  double sigma_xy_per_sqrt_m = 0.0;  // random error, sigma of a 1 m drive
  double sigma_yaw_per_sqrt_m = 0.0;
  double sigma_yaw_per_sqrt_rad = 0.0;  // per radian turned
  template <class V> void visit(V& v) {
    v("scale_error", scale_error, options::Range(-0.5, 0.5));
    v("yaw_drift_rad_per_m", yaw_drift_rad_per_m, options::Range(-10.0, 10.0));
    v("sigma_xy_per_sqrt_m", sigma_xy_per_sqrt_m, options::Range(0.0, 10.0));
    v("sigma_yaw_per_sqrt_m", sigma_yaw_per_sqrt_m, options::Range(0.0, 10.0));
    v("sigma_yaw_per_sqrt_rad", sigma_yaw_per_sqrt_rad, options::Range(0.0, 10.0));
  }
};

class OdometryModel {
 public:
  OdometryModel(OdometryNoise noise, uint64_t seed) : noise_(noise), rng_(seed) {}
  // T_odom_base after the robot has moved to `T_map_base`.
  Pose2 step(const Pose2& T_map_base);

 private:
  OdometryNoise noise_;
  std::mt19937_64 rng_;
  std::optional<Pose2> last_truth_;
  Pose2 T_odom_base_;
};

}  // namespace cairn::markers
