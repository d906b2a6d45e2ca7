#pragma once

// The extended model: the declared one plus a set of effects with parameter values, and
// what it predicts over one window between two scans.

#include <memory>
#include <string>
#include <vector>

#include "calib/calib_data.h"
#include "calib/effect.h"
#include "calib/windows.h"

namespace cairn::calib {

// A set of effects and their parameter values (one vector per effect, same order).
struct ModelState {
  std::vector<std::shared_ptr<const Effect>> effects;
  std::vector<std::vector<double>> parameters;

  void add(std::shared_ptr<const Effect> effect);  // at its identity
  bool has(const std::string& name) const;
  std::vector<std::string> names() const;
  std::vector<const double*> pointers() const;
  // The model's effect of type T (nullptr if none), and its index in `effects`.
  template <class T> const T* find(size_t* index) const {
    for (size_t k = 0; k < effects.size(); ++k) {
      if (auto* e = dynamic_cast<const T*>(effects[k].get())) {
        *index = k;
        return e;
      }
    }
    return nullptr;
  }
};

// Predicts, from the wheel travel, what SLAM and the gyro saw between two scan times.
// Times are seconds since the data's epoch.
class Predictor {
 public:
  // positions[i]: the base's map position at wheel point i (from the reference), for
  // effects that depend on where the robot is.
  // The gyro is taken to share the odometry's clock (both on the base computer).
  Predictor(const WheelTrack& wheels, std::vector<Eigen::Vector2d> positions, double declared_track_width_m,
            const GyroTrack* gyro = nullptr);

  Pose2 slamIncrement(const std::vector<std::shared_ptr<const Effect>>& effects, const std::vector<const double*>& p,
                      double t0_s, double t1_s) const;
  // The gyro reading integrated between the odometry times of two scan times.
  double measuredGyro(const std::vector<std::shared_ptr<const Effect>>& effects, const std::vector<const double*>& p,
                      double t0_s, double t1_s) const;
  // The gyro reading integrated over a window for a true heading change dyaw_rad.
  static double gyroIntegral(const std::vector<std::shared_ptr<const Effect>>& effects,
                             const std::vector<const double*>& p, double dyaw_rad, double duration_s);
  const WheelTrack& wheels() const { return wheels_; }
  double declaredTrackWidth() const { return track_width_m_; }

 private:
  const WheelTrack& wheels_;
  std::vector<Eigen::Vector2d> positions_;
  double track_width_m_;
  const GyroTrack* gyro_;
};

// Dead reckoning (T_odom_base at every wheel sample) from the declared wheel travel fed
// through the model's wheel and track-width effects; what a base driver with the
// corrected model would have published. positions[i] (may be empty) is where the base
// was at sample i, for effects that depend on it.
io::Trajectory deadReckoning(const ModelState& model, const std::vector<WheelSample>& wheels,
                             const std::vector<Eigen::Vector2d>& positions, double declared_track_width_m);

}  // namespace cairn::calib
