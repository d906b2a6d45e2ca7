#pragma once

// Tests only: a field of point landmarks, a robot driving laps of a circle through it, and
// seeded noisy odometry increments and range-bearing observations (with ids) of what lies
// within the sensor's range and field of view.

#include <cmath>
#include <random>
#include <vector>

#include "core/angles.h"
#include "landmarks/landmark_observation.h"
#include "landmarks/landmark_slam.h"

namespace cairn::landmarks::testing {

struct WorldStep {
  Pose2 truth;
  Pose2 odometry_increment;  // noisy, in the frame of the previous pose
  LandmarkScan scan;
};

struct TestWorldOptions {
  int steps = 600;            // 0.1 s each
  double radius_m = 10.0;
  double speed_mps = 1.0;
  // sigma per metre on x, 0.3 of it on y, and in rad per metre on yaw: the odometry motion
  // model's form with translation_per_translation = rotation_per_translation = odometry_noise.
  double odometry_noise = 0.05;
  double range_sigma_m = 0.05;
  double bearing_sigma_rad = 0.01;
  double max_range_m = 12.0;
  double fov_rad = kPi;      // centred on the sensor's x axis
  Pose2 T_base_sensor;
  uint64_t seed = 7;
  double clutter_probability = 0.0;  // per scan: one extra return from nowhere (id -1)
};

inline std::vector<Eigen::Vector2d> testLandmarks() {
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * kPi * k / 24.0;
    const double r = (k % 2 == 0) ? 6.5 : 13.5;  // inside and outside the circle
    p.emplace_back(r * std::cos(a), r * std::sin(a) + 10.0);
  }
  return p;
}

inline std::vector<WorldStep> simulate(const TestWorldOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const auto landmarks = testLandmarks();
  const double dt = 0.1, step = o.speed_mps * dt, dyaw = step / o.radius_m;
  std::vector<WorldStep> steps;
  Pose2 truth(0.0, 0.0, 0.0);  // the circle is centred at (0, radius)
  for (int k = 0; k < o.steps; ++k) {
    WorldStep s;
    const Pose2 u(o.radius_m * std::sin(dyaw), o.radius_m * (1 - std::cos(dyaw)), dyaw);
    truth = truth * u;
    const double sigma = o.odometry_noise * step;
    s.odometry_increment = Pose2(u.x() + sigma * normal(rng), u.y() + 0.3 * sigma * normal(rng), u.yaw() + sigma * normal(rng));
    s.truth = truth;
    s.scan.utime = (k + 1) * 100000;
    s.scan.T_base_sensor = o.T_base_sensor;
    s.scan.max_range_m = o.max_range_m;
    s.scan.min_bearing_rad = -0.5 * o.fov_rad;
    s.scan.max_bearing_rad = 0.5 * o.fov_rad;
    for (size_t j = 0; j < landmarks.size(); ++j) {
      const RangeBearing z = observe(truth, o.T_base_sensor, landmarks[j]);
      if (!s.scan.covers(z)) continue;
      LandmarkObservation obs;
      obs.z = {z.range_m + o.range_sigma_m * normal(rng), wrapAngle(z.bearing_rad + o.bearing_sigma_rad * normal(rng))};
      obs.range_sigma_m = o.range_sigma_m;
      obs.bearing_sigma_rad = o.bearing_sigma_rad;
      obs.id = static_cast<int64_t>(j);
      s.scan.observations.push_back(obs);
    }
    if (uniform(rng) < o.clutter_probability) {
      LandmarkObservation clutter;
      clutter.z = {1.0 + uniform(rng) * (o.max_range_m - 1.0), (uniform(rng) - 0.5) * o.fov_rad};
      clutter.range_sigma_m = o.range_sigma_m;
      clutter.bearing_sigma_rad = o.bearing_sigma_rad;
      s.scan.observations.push_back(clutter);
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

struct RunResult {
  double final_error_m = 0.0;
  double rmse_m = 0.0;
  double odometry_final_error_m = 0.0;
  double landmark_rmse_m = 0.0;   // of landmarks created by an observation with an id
  UpdateSummary summary;
  int landmarks = 0;
  int distinct_landmarks = 0;  // distinct ids among the landmarks created by an observation with one
};

template <class Filter>
RunResult run(Filter& filter, const std::vector<WorldStep>& steps) {
  RunResult r;
  Pose2 odometry;
  double sum = 0.0;
  for (const auto& s : steps) {
    filter.predict(s.odometry_increment, 0.1);
    r.summary.add(filter.update(s.scan));
    odometry = odometry * s.odometry_increment;
    sum += (filter.pose().translation() - s.truth.translation()).squaredNorm();
  }
  r.rmse_m = std::sqrt(sum / static_cast<double>(steps.size()));
  r.final_error_m = (filter.pose().translation() - steps.back().truth.translation()).norm();
  r.odometry_final_error_m = (odometry.translation() - steps.back().truth.translation()).norm();
  const auto truth = testLandmarks();
  double lsum = 0.0;
  int counted = 0;
  std::vector<bool> found(truth.size(), false);
  for (const auto& l : filter.landmarks()) {
    ++r.landmarks;
    if (l.known_id < 0) continue;
    if (!found[static_cast<size_t>(l.known_id)]) ++r.distinct_landmarks;
    found[static_cast<size_t>(l.known_id)] = true;
    lsum += (l.p_map - truth[static_cast<size_t>(l.known_id)]).squaredNorm();
    ++counted;
  }
  r.landmark_rmse_m = counted ? std::sqrt(lsum / counted) : 0.0;
  return r;
}

}  // namespace cairn::landmarks::testing
