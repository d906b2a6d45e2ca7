#pragma once

#include <random>
#include <string>

#include <Eigen/Core>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn {

// The odometry motion model of both particle filters (AMCL in libs/localization, the
// GMapping-style mapper in libs/particle_slam), in GMapping's form: the odometry increment
// (dx, dy, dyaw), in the frame of the previous pose, gets independent zero-mean Gaussian
// noise with standard deviations
//   x:   translation_per_translation * |dx| + translation_per_rotation * |dyaw| + 0.3 * translation_per_translation * |dy|
//   y:   translation_per_translation * |dy| + translation_per_rotation * |dyaw| + 0.3 * translation_per_translation * |dx|
//   yaw: rotation_per_rotation * |dyaw| + rotation_per_translation * |(dx, dy)|
// (GMapping's srr, str, stt, srt; defaults 0.1, 0.1, 0.2, 0.2). A step backwards is a
// negative dx, a turn on the spot a zero translation: neither needs a special case (as
// Thrun's rotate-translate-rotate form does). `tracked` first shrinks the increment by the
// skid-steer slip of the simulator's tracked base: ground motion = odometry * (1 - slip),
// slip = slip_base + slip_per_yaw_rate * |yaw rate|.
//
// Odometry that reports speed without its sign (Freiburg 079 when it backs up) measures
// reversed(true increment); the filters check that hypothesis against the scan, and
// clearlyOffM() says how far a scan must put the robot from the measured increment before
// that counts.
struct OdometryMotionModelOptions {
  std::string model = "differential";        // differential | tracked
  double translation_per_translation = 0.1;  // m/m     (GMapping srr)
  double translation_per_rotation = 0.1;     // m/rad   (GMapping str)
  double rotation_per_translation = 0.2;     // rad/m   (GMapping srt)
  double rotation_per_rotation = 0.2;        // rad/rad (GMapping stt)
  double slip_base = 0.0;                    // tracked only
  double slip_per_yaw_rate = 0.0;            // tracked only, per rad/s
  template <class V> void visit(V& v) {
    v("model", model, options::OneOf{"differential", "tracked"});
    v("translation_per_translation", translation_per_translation, options::Range(0.0, 10.0));
    v("translation_per_rotation", translation_per_rotation, options::Range(0.0, 10.0));
    v("rotation_per_translation", rotation_per_translation, options::Range(0.0, 10.0));
    v("rotation_per_rotation", rotation_per_rotation, options::Range(0.0, 10.0));
    v("slip_base", slip_base, options::Range(0.0, 0.9));
    v("slip_per_yaw_rate", slip_per_yaw_rate, options::Range(0.0, 1.0));
  }
};

class OdometryMotionModel {
 public:
  explicit OdometryMotionModel(const OdometryMotionModelOptions& options) : options_(options) {}
  const OdometryMotionModelOptions& options() const { return options_; }

  // The expected ground increment for an odometry increment over dt_s seconds.
  Pose2 meanIncrement(const Pose2& odometry_increment, double dt_s) const;
  // Standard deviations of (x, y, yaw) for an increment.
  Eigen::Vector3d sigmas(const Pose2& increment) const;

  // A pose drawn from p(x_t | x_{t-1}, u).
  Pose2 sample(const Pose2& from, const Pose2& odometry_increment, double dt_s, std::mt19937_64& rng) const;
  // log p(to | from, u), normalised, in the frame of `from`.
  double logDensity(const Pose2& from, const Pose2& odometry_increment, double dt_s, const Pose2& to) const;

  // The increment with its translation reversed: the robot's motion when odometry that
  // reports speed without its sign measured `increment` while backing up.
  static Pose2 reversed(const Pose2& increment) { return Pose2(-increment.x(), -increment.y(), increment.yaw()); }
  // How far (m) a pose the scan gives must lie from the increment's before the increment
  // counts as wrong: 3 sigma of the translation noise, and at least floor_m (a map cell).
  double clearlyOffM(const Pose2& increment, double floor_m) const;

 private:
  OdometryMotionModelOptions options_;
};

}  // namespace cairn
