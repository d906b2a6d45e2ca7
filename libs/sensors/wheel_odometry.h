#pragma once

// Dead reckoning from wheel encoder ticks with a differential-drive model. This is
// what a base driver publishes as ODOM_WHEEL, and what the calibrator re-runs with
// corrected parameters.

#include <cstdint>
#include <optional>

#include "core/options.h"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::sensors {

struct DiffDriveParameters {
  double wheel_radius_left_m = 0.077;
  double wheel_radius_right_m = 0.077;
  double track_width_m = 0.33;
  int ticks_per_revolution = 2000;
  template <class V> void visit(V& v) {
    v("wheel_radius_left_m", wheel_radius_left_m, options::Range(0.001, 5.0));
    v("wheel_radius_right_m", wheel_radius_right_m, options::Range(0.001, 5.0));
    v("track_width_m", track_width_m, options::Range(0.01, 10.0));
    v("ticks_per_revolution", ticks_per_revolution, options::Range(1, 1 << 24));
  }
};

struct OdometryTwist {
  double vx_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

class WheelOdometry {
 public:
  explicit WheelOdometry(DiffDriveParameters parameters) : parameters_(parameters) {}

  // Integrates the tick counters (cumulative, int64) and returns T_odom_base. The first
  // call only sets the reference counts.
  const Pose2& update(Utime utime, int64_t left_ticks, int64_t right_ticks);
  const Pose2& pose() const { return T_odom_base_; }
  const OdometryTwist& twist() const { return twist_; }

  // The body motion (forward distance, heading change) for tick increments.
  static std::pair<double, double> increment(const DiffDriveParameters& p, int64_t d_left, int64_t d_right);

 private:
  DiffDriveParameters parameters_;
  Pose2 T_odom_base_;
  OdometryTwist twist_;
  std::optional<int64_t> last_left_, last_right_;
  Utime last_utime_ = 0;
};

}  // namespace cairn::sensors
