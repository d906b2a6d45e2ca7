#include "localization/scan_beams.h"

#include <algorithm>
#include <cmath>

namespace cairn::localization {

ScanBeams selectBeams(const LaserScan& scan, const Pose2& T_base_laser, const BeamSelectionOptions& options,
                      BeamCounts* counts) {
  BeamCounts local;
  BeamCounts& c = counts ? *counts : local;
  c = BeamCounts{};
  const float range_min = std::max(scan.range_min_m, static_cast<float>(options.min_range_m));
  const float range_max = options.max_range_m > 0.0 ? std::min(scan.range_max_m, static_cast<float>(options.max_range_m))
                                                     : scan.range_max_m;
  std::vector<size_t> valid;
  std::vector<size_t> no_return;
  const size_t n = std::min(scan.ranges_m.size(), scan.angles_rad.size());
  for (size_t i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    if (!std::isfinite(scan.angles_rad[i]) || std::isnan(r) || r < range_min) {
      ++c.invalid;
    } else if (r > range_max) {
      ++c.no_return;
      no_return.push_back(i);
    } else {
      ++c.valid;
      valid.push_back(i);
    }
  }
  ScanBeams beams;
  beams.origin_base = T_base_laser.translation().cast<float>();
  beams.range_max_m = range_max;
  const float yaw = static_cast<float>(T_base_laser.yaw());
  const Eigen::Matrix2f R = T_base_laser.rotation().cast<float>();
  const auto pick = [&](const std::vector<size_t>& from, size_t limit, auto&& take) {
    if (from.empty()) return;
    const size_t m = std::min(from.size(), limit);
    const double step = static_cast<double>(from.size()) / static_cast<double>(m);
    for (size_t k = 0; k < m; ++k) take(from[static_cast<size_t>(static_cast<double>(k) * step)]);
  };
  const auto limit = static_cast<size_t>(options.max_beams);
  pick(valid, limit, [&](size_t i) {
    const float r = scan.ranges_m[i];
    const float a = scan.angles_rad[i];
    beams.endpoints_base.push_back(beams.origin_base + R * Eigen::Vector2f(r * std::cos(a), r * std::sin(a)));
    beams.ranges_m.push_back(r);
    beams.angles_base_rad.push_back(a + yaw);
  });
  // No-return beams in the same proportion as in the scan, for the beam model's z_max term.
  const size_t max_limit = valid.empty() ? 0 : (no_return.size() * limit + valid.size() - 1) / std::max<size_t>(1, valid.size() + no_return.size());
  pick(no_return, max_limit, [&](size_t i) { beams.max_range_angles_base_rad.push_back(scan.angles_rad[i] + yaw); });
  return beams;
}

}  // namespace cairn::localization
