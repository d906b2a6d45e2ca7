#include "sim/lidar_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/angles.h"

namespace cairn::sim {

double LidarSpec::angleOf(int beam) const {
  const double fov = degToRad(fov_deg);
  // A full turn does not repeat its first beam; a partial sweep spans both ends.
  const double step = fov_deg >= 360.0 ? fov / num_beams : fov / (num_beams - 1);
  return -0.5 * fov + step * beam;
}

double LidarSpec::timeOffsetOf(int beam) const {
  return (fov_deg / 360.0) / rate_hz * static_cast<double>(beam) / num_beams;
}

LidarSpec LidarOptions::spec() const {
  // Data sheet values; the Hokuyo and SICK sweeps are centred on the sensor's x axis.
  if (model == "rplidar_a2") return {360.0, 400, 10.0, 0.15, 12.0};
  if (model == "sick_lms") return {180.0, 361, 75.0, 0.1, 80.0};
  if (model == "sick_lms_1deg") return {180.0, 181, 75.0, 0.1, 80.0};
  if (model == "hokuyo_urg") return {240.0, 682, 10.0, 0.02, 4.0};
  if (model == "custom") return custom;
  throw std::invalid_argument("unknown lidar model " + model);
}

LidarModel::LidarModel(LidarOptions options, const EffectsOptions& effects, uint32_t seed)
    : options_(std::move(options)),
      spec_(options_.spec()),
      true_mount_(options_.declaredMount() * effects.lidar_mount_offset_xyyaw.pose()),
      range_scale_(effects.range_scale),
      range_bias_m_(effects.range_bias_m),
      latency_us_(secondsToUtime(effects.lidar_latency_s)),
      distortion_(effects.motion_distortion),
      unstamped_sweep_s_(effects.unstamped_sweep_s),
      rng_(seed) {
  if (unstamped_sweep_s_ * spec_.rate_hz > 1.0) {
    throw std::invalid_argument("effects.unstamped_sweep_s is longer than the lidar's scan period");
  }
  scan_.range_min_m = static_cast<float>(spec_.range_min_m);
  scan_.range_max_m = static_cast<float>(spec_.range_max_m);
  scan_.scan_period_s = static_cast<float>(1.0 / spec_.rate_hz);
  for (int i = 0; i < spec_.num_beams; ++i) {
    scan_.angles_rad.push_back(static_cast<float>(spec_.angleOf(i)));
    const bool stamped = distortion_ && unstamped_sweep_s_ <= 0.0;
    scan_.time_offset_s.push_back(stamped ? static_cast<float>(spec_.timeOffsetOf(i)) : 0.0f);
  }
  scan_.intensities.assign(static_cast<size_t>(spec_.num_beams), 0.0f);
}

double LidarModel::captureOffsetOf(int beam) const {
  if (unstamped_sweep_s_ > 0.0) return unstamped_sweep_s_ * beam / std::max(1, spec_.num_beams - 1);
  return distortion_ ? spec_.timeOffsetOf(beam) : 0.0;
}

void LidarModel::startSweep(Utime capture_utime) {
  const SunlightBurstOptions& sun = options_.sunlight_bursts;
  // Bursts start as a Poisson process, checked once a sweep (no draws while off).
  if (sun.bursts_per_minute > 0.0 && capture_utime >= burst_end_utime_ &&
      uniform_(rng_) < sun.bursts_per_minute / 60.0 / spec_.rate_hz) {
    burst_end_utime_ = capture_utime + secondsToUtime(sun.duration_s);
    burst_azimuth_rad_ = (2.0 * uniform_(rng_) - 1.0) * M_PI;
  }
  scan_.utime = capture_utime + latency_us_;
  scan_.ranges_m.assign(static_cast<size_t>(spec_.num_beams), std::numeric_limits<float>::infinity());
}

void LidarModel::castBeam(int beam, const World& world, const Pose2& T_world_base) {
  const Pose2 T_world_laser = T_world_base * true_mount_;
  const double angle = T_world_laser.yaw() + spec_.angleOf(beam);
  const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
  // Look a little past the limit so that scale and bias effects can push ranges across it.
  const auto hit = world.raycast(T_world_laser.translation(), direction, 1.5 * spec_.range_max_m + 1.0);
  float& range = scan_.ranges_m[static_cast<size_t>(beam)];
  range = hit ? measure(*hit) : std::numeric_limits<float>::infinity();
  const SunlightBurstOptions& sun = options_.sunlight_bursts;
  if (inSunlightBurst() && std::abs(wrapAngle(angle - burst_azimuth_rad_)) <= 0.5 * degToRad(sun.width_deg) &&
      uniform_(rng_) < sun.beam_probability) {
    range = shortRange(std::min(hit ? *hit : spec_.range_max_m, spec_.range_max_m));
  }
}

float LidarModel::shortRange(double below_m) {
  return static_cast<float>(spec_.range_min_m + uniform_(rng_) * (below_m - spec_.range_min_m));
}

float LidarModel::measure(double true_range) {
  if (options_.dropout_probability > 0 && uniform_(rng_) < options_.dropout_probability) {
    return std::numeric_limits<float>::quiet_NaN();
  }
  if (options_.sunlight_probability > 0 && uniform_(rng_) < options_.sunlight_probability) return shortRange(true_range);
  const double r = true_range * range_scale_ + range_bias_m_ + options_.range_noise_m * noise_(rng_);
  if (r > spec_.range_max_m) return std::numeric_limits<float>::infinity();
  return static_cast<float>(std::max(r, 0.0));
}

LaserScan LidarModel::finishSweep() const { return scan_; }

}  // namespace cairn::sim
