#pragma once

// A synthetic drive for the calibrator's tests: a base following smooth speed and turn
// profiles, with what its wheels, gyro and an ideal SLAM would report when the true
// model differs from the declared one.

#include <random>

#include "calib/calib_data.h"
#include "core/angles.h"

namespace cairn::calib::testing {

struct TrueModel {
  double scale_left = 1.0, scale_right = 1.0, track_scale = 1.0;
  double gyro_bias = 0.0, gyro_scale = 1.0;
  Pose2 mount_offset;        // true mount = declared * offset
  double time_offset_s = 0.0;  // scan stamps late by this much
  double early_common_scale = 1.0;  // both wheel radii scaled by this in the first half only
  double reference_noise_m = 0.01, reference_noise_rad = 0.003, gyro_noise = 0.002;
};

inline DeclaredModel declaredModel() {
  DeclaredModel d;
  d.odometry.wheel_radius_left_m = d.odometry.wheel_radius_right_m = 0.077;
  d.odometry.track_width_m = 0.33;
  d.T_base_laser = Pose2(0.1, 0.0, 0.0);
  return d;
}

inline CalibData syntheticDrive(const TrueModel& truth, double duration_s = 120.0, unsigned seed = 7) {
  const DeclaredModel declared = declaredModel();
  const double b_true = declared.odometry.track_width_m * truth.track_scale;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  CalibData data;
  const Utime t0 = 1'700'000'000'000'000;
  const double dt = 0.001;
  Pose2 T;
  double left = 0.0, right = 0.0;
  const Pose2 C = declared.T_base_laser * truth.mount_offset * declared.T_base_laser.inverse();
  std::vector<std::pair<double, Pose2>> truth_poses;
  for (int i = 0; i <= static_cast<int>(duration_s / dt); ++i) {
    const double t = i * dt;
    const double v = 0.45 + 0.2 * std::sin(0.31 * t) + 0.1 * std::sin(1.3 * t);
    const double w = 0.6 * std::sin(0.17 * t) + 0.35 * std::sin(0.53 * t + 1.0);
    if (i % 20 == 0) data.wheels.push_back({t0 + secondsToUtime(t), left, right});
    if (i % 5 == 0) {
      data.gyro.push_back({t0 + secondsToUtime(t), truth.gyro_scale * w + truth.gyro_bias + truth.gyro_noise * n01(rng)});
    }
    if (i % 100 == 0) {
      // SLAM tracks the frame C away from the base, and stamps late by the offset.
      const Pose2 slam = T * C * Pose2(truth.reference_noise_m * n01(rng), truth.reference_noise_m * n01(rng),
                                       truth.reference_noise_rad * n01(rng));
      data.reference.push_back({t0 + secondsToUtime(t + truth.time_offset_s), slam});
      data.ground_truth.push_back({t0 + secondsToUtime(t), T});
    }
    // Declared wheel travel: the true travel over the true radius scale.
    const double common = t < 0.5 * duration_s ? truth.early_common_scale : 1.0;
    left += (v - 0.5 * w * b_true) * dt / (common * truth.scale_left);
    right += (v + 0.5 * w * b_true) * dt / (common * truth.scale_right);
    T = T * Pose2::exp(Eigen::Vector3d(v * dt, 0.0, w * dt));
  }
  return data;
}

}  // namespace cairn::calib::testing
