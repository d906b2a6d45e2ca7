#include "mapping/range_data.h"

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("range data transforms origin, returns and misses") {
  RangeData data;
  data.origin = {0.1f, 0.f};
  data.returns = {{1.f, 0.f}};
  data.misses = {{0.f, 2.f}};
  const RangeData moved = transformRangeData(data, Pose2(1.0, 2.0, kPi / 2));
  CHECK(moved.origin.isApprox(Eigen::Vector2f(1.f, 2.1f)));
  CHECK(moved.returns[0].isApprox(Eigen::Vector2f(1.f, 3.f)));
  CHECK(moved.misses[0].isApprox(Eigen::Vector2f(-1.f, 2.f)));
}

TEST_CASE("voxel filter keeps one point per voxel") {
  const PointCloud points = {{0.01f, 0.01f}, {0.02f, 0.03f}, {0.3f, 0.f}, {-0.01f, 0.f}};
  const PointCloud kept = voxelFilter(points, 0.1);
  REQUIRE(kept.size() == 3);
  CHECK(kept[0] == points[0]);
  CHECK(kept[1] == points[2]);
}

TEST_CASE("adaptive voxel filter keeps at least min_num_points when it can") {
  PointCloud line;
  for (int i = 0; i < 1000; ++i) line.push_back({0.01f * i, 0.f});  // 10 m line
  line.push_back({100.f, 0.f});                                      // out of range
  AdaptiveVoxelFilterOptions options;
  options.max_length_m = 0.5;
  options.min_num_points = 200;
  options.max_range_m = 50.0;
  const PointCloud kept = adaptiveVoxelFilter(line, options);
  CHECK(kept.size() >= 200);
  CHECK(kept.size() < 1000);
  for (const auto& p : kept) CHECK(p.x() < 50.f);
  options.min_num_points = 5;
  CHECK(adaptiveVoxelFilter(line, options).size() == 20);  // 0.5 m voxels over 10 m
}

}  // namespace cairn::mapping
