#include "mapping/range_data.h"

#include <cmath>
#include <unordered_set>

namespace cairn::mapping {

PointCloud transformPoints(const PointCloud& points_b, const Pose2& T_a_b) {
  const Eigen::Matrix2f R = T_a_b.rotation().cast<float>();
  const Eigen::Vector2f t = T_a_b.translation().cast<float>();
  PointCloud points_a;
  points_a.reserve(points_b.size());
  for (const auto& p : points_b) points_a.push_back(R * p + t);
  return points_a;
}

RangeData transformRangeData(const RangeData& data_b, const Pose2& T_a_b) {
  RangeData data_a;
  data_a.origin = (T_a_b * data_b.origin.cast<double>()).cast<float>();
  data_a.returns = transformPoints(data_b.returns, T_a_b);
  data_a.misses = transformPoints(data_b.misses, T_a_b);
  return data_a;
}

PointCloud voxelFilter(const PointCloud& points, double size_m) {
  std::unordered_set<uint64_t> seen;
  seen.reserve(points.size() * 2);
  PointCloud kept;
  kept.reserve(points.size());
  const double inverse = 1.0 / size_m;
  for (const auto& p : points) {
    const auto ix = static_cast<int32_t>(std::floor(p.x() * inverse));
    const auto iy = static_cast<int32_t>(std::floor(p.y() * inverse));
    const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(ix)) << 32) | static_cast<uint32_t>(iy);
    if (seen.insert(key).second) kept.push_back(p);
  }
  return kept;
}

PointCloud adaptiveVoxelFilter(const PointCloud& points, const AdaptiveVoxelFilterOptions& options) {
  PointCloud in_range;
  const float max_range_sq = static_cast<float>(options.max_range_m * options.max_range_m);
  for (const auto& p : points) {
    if (p.squaredNorm() <= max_range_sq) in_range.push_back(p);
  }
  const size_t min_points = static_cast<size_t>(options.min_num_points);
  if (in_range.size() <= min_points) return in_range;
  PointCloud result = voxelFilter(in_range, options.max_length_m);
  if (result.size() >= min_points) return result;
  // Binary search for the largest voxel size that keeps enough points.
  double high = options.max_length_m;
  double low = high;
  while (true) {
    low /= 2.0;
    result = voxelFilter(in_range, low);
    if (result.size() >= min_points || low < 1e-3) break;
  }
  for (int i = 0; i < 6 && high / low > 1.1; ++i) {
    const double mid = (low + high) / 2.0;
    PointCloud candidate = voxelFilter(in_range, mid);
    if (candidate.size() >= min_points) {
      low = mid;
      result = std::move(candidate);
    } else {
      high = mid;
    }
  }
  return result;
}

}  // namespace cairn::mapping
