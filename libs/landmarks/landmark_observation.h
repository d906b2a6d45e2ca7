#pragma once

// What a landmark sensor reports for one scan, in its own frame: point landmarks as range and
// bearing with their noise, the region the sensor could see (so that a filter knows which
// landmarks it should have seen), and where the sensor sits on the base.

#include <cstdint>
#include <vector>

#include "core/angles.h"
#include "core/pose2.h"
#include "core/time.h"
#include "landmarks/range_bearing.h"

namespace cairn::landmarks {

struct LandmarkObservation {
  RangeBearing z;
  double range_sigma_m = 0.1;
  double bearing_sigma_rad = 0.01;
  double diameter_m = 0.0;  // 0: not measured
  int64_t id = -1;          // a known identity (simulator, data sets); -1: unknown
  Eigen::Matrix2d covariance() const {
    return Eigen::Vector2d(range_sigma_m * range_sigma_m, bearing_sigma_rad * bearing_sigma_rad).asDiagonal();
  }
};

struct LandmarkScan {
  Utime utime = 0;
  Pose2 T_base_sensor;
  double max_range_m = 0.0;      // landmarks beyond this range were not looked for
  double min_bearing_rad = -kPi;
  double max_bearing_rad = kPi;
  std::vector<LandmarkObservation> observations;

  // True if a landmark at z lay where this scan looked (range and field of view).
  bool covers(const RangeBearing& z) const {
    return z.range_m <= max_range_m && z.bearing_rad >= min_bearing_rad && z.bearing_rad <= max_bearing_rad;
  }
};

}  // namespace cairn::landmarks
