#include "sim/inertial_model.h"

#include <cmath>

#include "core/angles.h"

namespace cairn::sim {

namespace {
constexpr double kGravity = 9.80665;
constexpr double kEarthRadius = 6378137.0;
}  // namespace

ImuModel::ImuModel(ImuOptions options, const EffectsOptions& effects, uint32_t seed)
    : options_(options), effects_(effects), bias_radps_(effects.gyro_bias_radps), rng_(seed) {}

ImuSample ImuModel::sample(Utime utime, double yaw_rate_radps, double accel_x_mps2, double accel_y_mps2, double dt) {
  bias_radps_ += effects_.gyro_bias_walk_radps_per_sqrt_s * std::sqrt(std::max(dt, 0.0)) * normal_(rng_);
  ImuSample imu;
  imu.utime = utime + secondsToUtime(effects_.imu_latency_s);
  imu.gyro_noise_radps = options_.gyro_noise_radps;
  imu.accel_noise_mps2 = options_.accel_noise_mps2;
  imu.angular_velocity_radps[0] = options_.gyro_noise_radps * normal_(rng_);
  imu.angular_velocity_radps[1] = options_.gyro_noise_radps * normal_(rng_);
  imu.angular_velocity_radps[2] =
      yaw_rate_radps * effects_.gyro_scale + bias_radps_ + options_.gyro_noise_radps * normal_(rng_);
  imu.linear_acceleration_mps2[0] = accel_x_mps2 + effects_.accel_bias_mps2 + options_.accel_noise_mps2 * normal_(rng_);
  imu.linear_acceleration_mps2[1] = accel_y_mps2 + options_.accel_noise_mps2 * normal_(rng_);
  imu.linear_acceleration_mps2[2] = kGravity + options_.accel_noise_mps2 * normal_(rng_);
  return imu;
}

GpsModel::GpsModel(GpsOptions options, uint32_t seed) : options_(std::move(options)), rng_(seed) {}

std::optional<GpsFix> GpsModel::sample(Utime utime, double since_start_s, const Eigen::Vector2d& p_enu) {
  for (const auto& outage : options_.outages_s) {
    if (since_start_s >= outage[0] && since_start_s <= outage[1]) return std::nullopt;
  }
  const double east = p_enu.x() + options_.noise_m * normal_(rng_);
  const double north = p_enu.y() + options_.noise_m * normal_(rng_);
  GpsFix fix;
  fix.utime = utime;
  fix.sigma_m = options_.noise_m;
  fix.latitude_deg = options_.datum_latitude_deg + radToDeg(north / kEarthRadius);
  fix.longitude_deg =
      options_.datum_longitude_deg + radToDeg(east / (kEarthRadius * std::cos(degToRad(options_.datum_latitude_deg))));
  fix.altitude_m = options_.datum_altitude_m + options_.noise_m * normal_(rng_);
  return fix;
}

}  // namespace cairn::sim
