#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/laser_scan.h"
#include "core/options.h"
#include "core/pose2.h"

namespace cairn::localization {

// The beams of one scan a sensor model looks at, in the base frame.
struct ScanBeams {
  Eigen::Vector2f origin_base = Eigen::Vector2f::Zero();  // the lidar in the base frame
  std::vector<Eigen::Vector2f> endpoints_base;            // valid returns
  std::vector<float> ranges_m;                            // of the same beams
  std::vector<float> angles_base_rad;                     // beam directions in the base frame
  std::vector<float> max_range_angles_base_rad;           // no-return beams (beam model only)
  float range_max_m = 0.0f;
  bool empty() const { return endpoints_base.empty(); }
};

struct BeamSelectionOptions {
  int max_beams = 60;  // evenly spaced over the valid returns; nav2's laser_max_beams
  double min_range_m = 0.0;   // on top of the scan's own range_min (0: the scan's)
  double max_range_m = 0.0;   // on top of the scan's own range_max (0: the scan's)
  template <class V> void visit(V& v) {
    v("max_beams", max_beams, options::Range(1, 100000));
    v("min_range_m", min_range_m, options::Range(0.0, 1000.0));
    v("max_range_m", max_range_m, options::Range(0.0, 1000.0));
  }
};

struct BeamCounts {
  int valid = 0;      // returns inside the range limits
  int no_return = 0;  // beyond range_max or +inf
  int invalid = 0;    // NaN, negative, shorter than range_min, non-finite angle
};

// Selects up to max_beams valid returns, evenly spaced, and puts them in the base frame.
ScanBeams selectBeams(const LaserScan& scan, const Pose2& T_base_laser, const BeamSelectionOptions& options,
                      BeamCounts* counts = nullptr);

}  // namespace cairn::localization
