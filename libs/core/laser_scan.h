#pragma once

#include <vector>

#include "core/time.h"

namespace cairn {

// One lidar sweep in the sensor frame, without any bus type. Beam i was captured at
// utime + time_offset_s[i]; a range outside [range_min_m, range_max_m] (or NaN/inf)
// is "no return".
struct LaserScan {
  Utime utime = 0;
  float range_min_m = 0.0f;
  float range_max_m = 0.0f;
  float scan_period_s = 0.0f;
  std::vector<float> ranges_m;
  std::vector<float> angles_rad;
  std::vector<float> time_offset_s;
  std::vector<float> intensities;

  size_t size() const { return ranges_m.size(); }
  bool isValid(size_t i) const {
    const float r = ranges_m[i];
    return r >= range_min_m && r <= range_max_m;  // false for NaN
  }
};

}  // namespace cairn
