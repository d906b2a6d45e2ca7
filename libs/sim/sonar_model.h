#pragma once

// A ring of ultrasonic range sensors around the base: each reports the nearest echo in
// its cone (sampled by a few rays), with Gaussian noise.

#include <random>
#include <vector>

#include "core/options.h"
#include "core/pose2.h"
#include "core/time.h"
#include "sim/world.h"

namespace cairn::sim {

struct SonarOptions {
  bool enabled = false;
  double rate_hz = 10.0;
  int count = 8;                 // evenly spaced around the ring, the first facing forward
  double ring_radius_m = 0.2;
  double fov_deg = 25.0;
  double range_min_m = 0.05;
  double range_max_m = 5.0;
  double noise_m = 0.01;
  int rays_per_cone = 5;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("rate_hz", rate_hz, options::Range(0.1, 100.0));
    v("count", count, options::Range(1, 64));
    v("ring_radius_m", ring_radius_m, options::Range(0.0, 5.0));
    v("fov_deg", fov_deg, options::Range(0.0, 120.0));
    v("range_min_m", range_min_m, options::Range(0.0, 10.0));
    v("range_max_m", range_max_m, options::Range(0.1, 50.0));
    v("noise_m", noise_m, options::Range(0.0, 1.0));
    v("rays_per_cone", rays_per_cone, options::Range(1, 64));
  }
  bool isValid(std::string* error) const {
    if (range_min_m < range_max_m) return true;
    *error = "range_min_m must be below range_max_m";
    return false;
  }
};

struct SonarReading {
  Utime utime = 0;
  float range_min_m = 0.0f;
  float range_max_m = 0.0f;
  float fov_rad = 0.0f;
  std::vector<float> ranges_m;  // +inf: no echo within range_max_m
  std::vector<Pose2> T_base_sonar;
};

class SonarModel {
 public:
  SonarModel(SonarOptions options, uint32_t seed);
  SonarReading measure(Utime utime, const World& world, const Pose2& T_world_base);

 private:
  SonarOptions options_;
  std::vector<Pose2> T_base_sonar_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace cairn::sim
