#include "sim/sonar_model.h"

#include <cmath>
#include <limits>

#include "core/angles.h"

namespace cairn::sim {

SonarModel::SonarModel(SonarOptions options, uint32_t seed) : options_(options), rng_(seed) {
  for (int i = 0; i < options_.count; ++i) {
    const double a = 2.0 * kPi * i / options_.count;
    T_base_sonar_.emplace_back(options_.ring_radius_m * std::cos(a), options_.ring_radius_m * std::sin(a), a);
  }
}

SonarReading SonarModel::measure(Utime utime, const World& world, const Pose2& T_world_base) {
  SonarReading reading;
  reading.utime = utime;
  reading.range_min_m = static_cast<float>(options_.range_min_m);
  reading.range_max_m = static_cast<float>(options_.range_max_m);
  reading.fov_rad = static_cast<float>(degToRad(options_.fov_deg));
  reading.T_base_sonar = T_base_sonar_;
  const int rays = options_.rays_per_cone;
  for (const Pose2& T_base_sonar : T_base_sonar_) {
    const Pose2 T_world_sonar = T_world_base * T_base_sonar;
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < rays; ++k) {
      const double offset = rays == 1 ? 0.0 : (static_cast<double>(k) / (rays - 1) - 0.5) * reading.fov_rad;
      const double a = T_world_sonar.yaw() + offset;
      if (auto hit = world.raycast(T_world_sonar.translation(), {std::cos(a), std::sin(a)}, options_.range_max_m, Ray::kSound)) {
        nearest = std::min(nearest, *hit);
      }
    }
    const double r = std::isfinite(nearest) ? std::max(0.0, nearest + options_.noise_m * noise_(rng_)) : nearest;
    reading.ranges_m.push_back(static_cast<float>(r));
  }
  return reading;
}

}  // namespace cairn::sim
