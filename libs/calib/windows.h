#pragma once

// Windows between two scans of the reference trajectory: what SLAM saw (the increment)
// and what the gyro measured, plus the candidate causes of a residual (turn rate,
// speed, acceleration, heading, position) for the diagnosis.

#include <vector>

#include "calib/calib_data.h"
#include "core/options.h"

namespace cairn::calib {

struct Window {
  double t0_s = 0.0, t1_s = 0.0;  // seconds since the epoch, scan times
  Pose2 T_map_base0;              // the reference pose at t0
  Pose2 reference;                // T_base(t0)^-1 * T_base(t1) from SLAM
  double path_m = 0.0;            // reference path length
  double dyaw_rad = 0.0;          // reference heading change, unwrapped
  bool has_gyro = false;
  // False where the scans do not constrain SLAM's translation (observability.h): its
  // translation residual measures the odometry prior, and only the heading counts.
  bool translation_constrained = true;
  // Causes.
  double speed_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double accel_mps2 = 0.0;
};

struct WindowOptions {
  double length_s = 2.0;           // fitting windows: this long (non-overlapping)
  double eval_length_m = 2.0;      // evaluation windows: this much reference path
  double max_gap_s = 0.5;          // a larger gap between reference poses ends a window
  double min_motion_m = 0.05;      // windows with less motion (and turn) are dropped
  double min_turn_rad = 0.02;
  // A window whose scans have, in more than max_unconstrained_fraction of them, fewer than
  // min_constraining_points on the direction they constrain least keeps only its heading.
  double min_constraining_points = 20.0;
  double max_unconstrained_fraction = 0.3;
  template <class V> void visit(V& v) {
    v("min_constraining_points", min_constraining_points, options::Range(0.0, 1e6));
    v("max_unconstrained_fraction", max_unconstrained_fraction, options::Range(0.0, 1.0));
    v("length_s", length_s, options::Range(0.1, 600.0));
    v("eval_length_m", eval_length_m, options::Range(0.1, 1000.0));
    v("max_gap_s", max_gap_s, options::Range(0.01, 60.0));
    v("min_motion_m", min_motion_m, options::Range(0.0, 100.0));
    v("min_turn_rad", min_turn_rad, options::Range(0.0, 10.0));
  }
};

// The reference trajectory in seconds since `epoch`, each stamp moved by
// `scan_time_shift_s` (the mid-sweep time of the scans).
struct TimedPose {
  double t_s;
  Pose2 pose;
};
std::vector<TimedPose> relativeTimes(const io::Trajectory& trajectory, Utime epoch, double scan_time_shift_s);

// Gyro samples in seconds since the epoch, with the trapezoidal integral.
class GyroTrack {
 public:
  GyroTrack(const std::vector<GyroSample>& samples, Utime epoch);
  bool covers(double t0_s, double t1_s) const;
  double integral(double t0_s, double t1_s) const;

 private:
  double cumulativeAt(double t_s) const;
  std::vector<double> t_s_, rate_, cumulative_;
};

enum class WindowKind { kDuration, kPathLength };

// Consecutive, non-overlapping windows covered by the wheel track.
std::vector<Window> makeWindows(const std::vector<TimedPose>& reference, const WheelTrack& wheels,
                                const GyroTrack* gyro, const WindowOptions& options, WindowKind kind);

// The map position of the reference at each wheel point (nearest in time).
std::vector<Eigen::Vector2d> positionsAt(const std::vector<TimedPose>& reference, const WheelTrack& wheels);

}  // namespace cairn::calib
