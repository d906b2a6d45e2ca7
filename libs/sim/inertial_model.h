#pragma once

// A 6-axis IMU (gyro and accelerometer) with white noise, bias, bias random walk and
// scale, and a GNSS receiver with white noise and outages, on a local ENU tangent plane.

#include <random>
#include <vector>

#include "core/options.h"
#include "core/pose2.h"
#include "sim/effects.h"
#include "sim/sensor_data.h"

namespace cairn::sim {

struct ImuOptions {
  bool enabled = true;
  double rate_hz = 200.0;
  double gyro_noise_radps = 0.002;
  double accel_noise_mps2 = 0.02;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("rate_hz", rate_hz, options::Range(1.0, 2000.0));
    v("gyro_noise_radps", gyro_noise_radps, options::Range(0.0, 1.0));
    v("accel_noise_mps2", accel_noise_mps2, options::Range(0.0, 10.0));
  }
};

struct GpsOptions {
  bool enabled = false;
  double rate_hz = 2.5;
  double noise_m = 1.0;
  double datum_latitude_deg = 48.8566;
  double datum_longitude_deg = 2.3522;
  double datum_altitude_m = 35.0;
  std::vector<std::vector<double>> outages_s;  // [start, end] since the simulation start
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("rate_hz", rate_hz, options::Range(0.1, 100.0));
    v("noise_m", noise_m, options::Range(0.0, 100.0));
    v("datum_latitude_deg", datum_latitude_deg, options::Range(-89.0, 89.0));
    v("datum_longitude_deg", datum_longitude_deg, options::Range(-180.0, 180.0));
    v("datum_altitude_m", datum_altitude_m, options::Range(-1000.0, 10000.0));
    v("outages_s", outages_s);
  }
  bool isValid(std::string* error) const {
    for (const auto& outage : outages_s) {
      if (outage.size() != 2 || outage[0] > outage[1]) {
        *error = "each outage is [start_s, end_s] with start before end";
        return false;
      }
    }
    return true;
  }
};

class ImuModel {
 public:
  ImuModel(ImuOptions options, const EffectsOptions& effects, uint32_t seed);
  // A sample for the true yaw rate and body accelerations, after dt since the last.
  ImuSample sample(Utime utime, double yaw_rate_radps, double accel_x_mps2, double accel_y_mps2, double dt);
  double gyroBias() const { return bias_radps_; }

 private:
  ImuOptions options_;
  EffectsOptions effects_;
  double bias_radps_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

class GpsModel {
 public:
  GpsModel(GpsOptions options, uint32_t seed);
  // A fix at the true position, or nothing during an outage.
  std::optional<GpsFix> sample(Utime utime, double since_start_s, const Eigen::Vector2d& p_enu);

 private:
  GpsOptions options_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace cairn::sim
