#pragma once

// The planar state the fusion filters estimate, and what an input can observe of it.
// The state lives in the odom frame (REP-105): a smooth, continuous estimate of the
// base that never jumps; velocities and the yaw rate are in base_link.

#include <Eigen/Core>

namespace cairn::fusion {

enum StateIndex : int {
  kX = 0,      // m, odom frame
  kY,          // m
  kYaw,        // rad, wrapped to [-pi, pi)
  kVx,         // m/s forward, base_link
  kVy,         // m/s lateral
  kYawRate,    // rad/s
  kAx,         // m/s^2 forward acceleration
  kGyroBias,   // rad/s, added to the true yaw rate by the gyro
  kStateSize
};

// The 2D counterpart of robot_localization's 15 booleans: each input says which of
// these it fuses. kObsAy is the lateral (centripetal) acceleration vx * yaw rate.
enum Observable : int { kObsX = 0, kObsY, kObsYaw, kObsVx, kObsVy, kObsYawRate, kObsAx, kObsAy, kObservableCount };

using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;
using ObservableVector = Eigen::Matrix<double, kObservableCount, 1>;
using ObservableMatrix = Eigen::Matrix<double, kObservableCount, kObservableCount>;

const char* observableName(int observable);

}  // namespace cairn::fusion
