#pragma once

// A drive for the scan-residual tests: a laser on a base circling twice in a 10 m x 6 m
// room, its scans cast against the walls; optionally each beam is captured one after
// another over a sweep (first to last beam) that the scans give no times for.

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "calib/windows.h"
#include "core/angles.h"
#include "core/laser_scan.h"

namespace cairn::calib::testing {

constexpr double kWalls[4] = {0.0, 10.0, 0.0, 6.0};  // x_min, x_max, y_min, y_max

inline double castRay(const Eigen::Vector2d& o, double angle) {
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  double best = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const double wall = kWalls[2 * axis + side];
      if (std::abs(d[axis]) < 1e-12) continue;
      const double t = (wall - o[axis]) / d[axis];
      if (t > 0) best = std::min(best, t);
    }
  }
  return best;
}

struct Drive {
  std::vector<LaserScan> scans;
  std::vector<TimedPose> reference;  // the base at each scan's mean capture time
  std::vector<Eigen::Vector3d> twists;  // the base's twist at each scan
};

// The base on a circle of 2 m radius, once per 15 s: 0.84 m/s and 0.42 rad/s.
inline Pose2 basePose(double t) {
  const double phase = 2.0 * kPi * t / 15.0;
  return Pose2(5.0 + 2.0 * std::cos(phase), 3.0 + 2.0 * std::sin(phase), phase + 0.5 * kPi);
}

inline Drive drive(const Pose2& T_base_laser, double noise_m = 0.0, double sweep_s = 0.0) {
  Drive out;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int beams = 180;  // 2 degree steps
  for (int i = 0; i < 300; ++i) {
    const double t = 0.1 * i;
    LaserScan scan;
    scan.utime = secondsToUtime(t);
    scan.range_min_m = 0.1f;
    scan.range_max_m = 20.0f;
    for (int b = 0; b < beams; ++b) {
      const double a = degToRad(2.0 * b - 180.0);
      const Pose2 laser = basePose(t + (static_cast<double>(b) / (beams - 1) - 0.5) * sweep_s) * T_base_laser;
      scan.angles_rad.push_back(static_cast<float>(a));
      scan.ranges_m.push_back(static_cast<float>(castRay(laser.translation(), laser.yaw() + a) + noise_m * noise(rng)));
    }
    out.scans.push_back(scan);
    out.reference.push_back({t, basePose(t)});
    out.twists.push_back(basePose(t).between(basePose(t + 1e-3)).log() / 1e-3);
  }
  return out;
}

}  // namespace cairn::calib::testing
