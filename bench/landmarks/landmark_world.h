#pragma once

// The bench's simulated landmark world: a seeded field of poles, a robot driving two laps of
// a closed, wavy loop through it, and odometry and range-bearing observations with effects
// drawn at random per seed (odometry noise level, sensor mount, clutter, field of view), so
// that a filter setting chosen on some seeds is judged on worlds it never saw.

#include <cmath>
#include <random>
#include <vector>

#include "core/angles.h"
#include "core/odometry_motion_model.h"
#include "landmarks/landmark_observation.h"

namespace cairn::bench {

struct LandmarkStep {
  Pose2 odometry_increment;  // in the frame of the previous pose
  landmarks::LandmarkScan scan;
  Pose2 truth;               // the pose after the increment (sim); the reference (Victoria Park)
};

struct WorldDraw {
  double odometry_scale = 1.0;  // the world's motion noise, in units of the filters' default model
  double clutter_probability = 0.0;
  double fov_rad = kPi;
  Pose2 T_base_sensor;
  int poles = 0;
};

inline std::vector<LandmarkStep> simulateLandmarkWorld(uint64_t seed, WorldDraw* draw,
                                                       std::vector<Eigen::Vector2d>* poles_out) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  WorldDraw d;
  d.odometry_scale = 0.1 + 0.4 * uniform(rng);        // 0.1 .. 0.5 of the default model
  d.clutter_probability = 0.3 * uniform(rng);
  d.fov_rad = degToRad(180.0 + 90.0 * uniform(rng));  // 180 .. 270 degree lidars
  d.T_base_sensor = Pose2(0.6 * uniform(rng) - 0.1, 0.4 * uniform(rng) - 0.2, 0.0);
  // Poles in a 70 m x 50 m field, at least 3 m apart.
  std::vector<Eigen::Vector2d> poles;
  const int wanted = 40 + static_cast<int>(40 * uniform(rng));
  for (int tries = 0; tries < 10000 && static_cast<int>(poles.size()) < wanted; ++tries) {
    const Eigen::Vector2d p(70.0 * uniform(rng) - 35.0, 50.0 * uniform(rng) - 25.0);
    bool free = true;
    for (const auto& q : poles) free = free && (p - q).norm() > 3.0;
    if (free) poles.push_back(p);
  }
  d.poles = static_cast<int>(poles.size());
  // The loop: an ellipse 25 x 15 m with a seeded wave on its radius, driven at 1 m/s, 10 Hz.
  const double wave_amp = 0.15 * uniform(rng), wave_k = 2.0 + std::floor(3.0 * uniform(rng));
  auto loop = [&](double s) {
    const double r = 1.0 + wave_amp * std::sin(wave_k * s);
    return Eigen::Vector2d(25.0 * r * std::cos(s), 15.0 * r * std::sin(s));
  };
  OdometryMotionModelOptions noise;
  noise.translation_per_translation *= d.odometry_scale;
  noise.translation_per_rotation *= d.odometry_scale;
  noise.rotation_per_translation *= d.odometry_scale;
  noise.rotation_per_rotation *= d.odometry_scale;
  const OdometryMotionModel model(noise);
  // Dense samples of the path, walked at 0.1 m per step.
  std::vector<Pose2> path;
  const int dense = 200000;
  Eigen::Vector2d last = loop(0.0);
  double travelled = 0.0;
  for (int i = 1; i <= 2 * dense; ++i) {
    const double s = 2.0 * kPi * i / dense;
    const Eigen::Vector2d p = loop(s);
    travelled += (p - last).norm();
    if (travelled >= 0.1) {
      const Eigen::Vector2d ahead = loop(s + 1e-4) - p;
      path.emplace_back(p, std::atan2(ahead.y(), ahead.x()));
      travelled = 0.0;
    }
    last = p;
  }
  const double range_sigma = 0.03, bearing_sigma = degToRad(0.5), max_range = 20.0;
  std::vector<LandmarkStep> steps;
  Pose2 previous = path.front();
  const Pose2 start = path.front();
  for (size_t k = 1; k < path.size(); ++k) {
    LandmarkStep step;
    const Pose2 u = previous.inverse() * path[k];
    // Odometry measures the true increment plus the motion model's noise.
    const Eigen::Vector3d sig = model.sigmas(u);
    step.odometry_increment = Pose2(u.x() + sig.x() * normal(rng), u.y() + sig.y() * normal(rng),
                                    u.yaw() + sig.z() * normal(rng));
    step.truth = start.inverse() * path[k];  // in the map frame the first pose defines
    step.scan.utime = static_cast<Utime>(k) * 100000;
    step.scan.T_base_sensor = d.T_base_sensor;
    step.scan.max_range_m = max_range;
    step.scan.min_bearing_rad = -0.5 * d.fov_rad;
    step.scan.max_bearing_rad = 0.5 * d.fov_rad;
    for (size_t j = 0; j < poles.size(); ++j) {
      const landmarks::RangeBearing z = landmarks::observe(path[k], d.T_base_sensor, poles[j]);
      if (!step.scan.covers(z) || uniform(rng) < 0.05) continue;  // 5% missed detections
      landmarks::LandmarkObservation o;
      o.z = {z.range_m + range_sigma * normal(rng), wrapAngle(z.bearing_rad + bearing_sigma * normal(rng))};
      o.range_sigma_m = range_sigma;
      o.bearing_sigma_rad = bearing_sigma;
      o.id = static_cast<int64_t>(j);
      step.scan.observations.push_back(o);
    }
    if (uniform(rng) < d.clutter_probability) {
      landmarks::LandmarkObservation o;
      o.z = {1.0 + (max_range - 1.0) * uniform(rng), (uniform(rng) - 0.5) * d.fov_rad};
      o.range_sigma_m = range_sigma;
      o.bearing_sigma_rad = bearing_sigma;
      step.scan.observations.push_back(o);
    }
    steps.push_back(std::move(step));
    previous = path[k];
  }
  if (draw) *draw = d;
  if (poles_out) {
    poles_out->clear();
    for (const auto& p : poles) poles_out->push_back(start.inverse() * p);
  }
  return steps;
}

}  // namespace cairn::bench
