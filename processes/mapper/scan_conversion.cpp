#include "scan_conversion.h"

#include <cmath>

namespace cairn::mapper {

mapping::RangeData toRangeData(const cairn::laser_scan_t& scan, const Pose2& T_base_laser, ConversionCounts* counts) {
  mapping::RangeData laser;
  const size_t n = std::min(scan.ranges_m.size(), scan.angles_rad.size());
  for (size_t i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    const float a = scan.angles_rad[i];
    const Eigen::Vector2f direction(std::cos(a), std::sin(a));
    if (std::isnan(r) || r < 0.0f || !std::isfinite(a)) {
      ++counts->invalid;
    } else if (r > scan.range_max_m) {
      laser.misses.push_back(direction);
      ++counts->misses;
    } else if (r >= scan.range_min_m) {
      laser.returns.push_back(r * direction);
      ++counts->returns;
    } else {
      ++counts->invalid;  // closer than the sensor can measure
    }
  }
  return mapping::transformRangeData(laser, T_base_laser);
}

}  // namespace cairn::mapper
