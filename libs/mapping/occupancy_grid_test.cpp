#include "mapping/occupancy_grid.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("occupancy grid fuses placed submaps in map_server layout") {
  auto submap = std::make_shared<Submap>(0, Pose2(), ProbabilityGridOptions{});
  RangeData scan;
  scan.returns = {{1.01f, 0.01f}};
  for (int k = 0; k < 5; ++k) submap->insert(scan, true);
  // The same submap seen twice, the second copy turned by 90 degrees about the map origin.
  const OccupancyGrid map = renderOccupancyGrid({submap, submap}, {Pose2(), Pose2(0.0, 0.0, kPi / 2)}, 0.05);
  REQUIRE(map.width > 0);
  auto valueAt = [&](double x, double y) {
    const int cx = static_cast<int>(std::floor((x - map.origin_x_m) / map.resolution_m));
    const int cy = static_cast<int>(std::floor((y - map.origin_y_m) / map.resolution_m));
    return static_cast<int>(map.at(cx, cy));
  };
  CHECK(valueAt(1.01, 0.01) > 70);
  CHECK(valueAt(-0.01, 1.01) > 70);
  CHECK(valueAt(0.5, 0.01) < 50);
  CHECK(valueAt(0.5, 0.01) >= 0);
  CHECK(valueAt(0.7, 0.7) == -1);
  // The box of known cells: the rotated ray runs along x in [-0.05, 0), the first along y in [0, 0.05).
  CHECK(map.origin_x_m == Approx(-0.05).margin(1e-6));
  CHECK(map.origin_y_m == Approx(0.0).margin(1e-6));
}

namespace {

// A ring of returns around `center`, a few beams from it: each submap sees a different patch.
RangeData ringScan(const Eigen::Vector2f& center, float radius, float phase) {
  RangeData scan;
  scan.origin = center;
  for (int k = 0; k < 24; ++k) {
    const float a = phase + static_cast<float>(k) * 0.2618f;
    scan.returns.push_back(center + radius * Eigen::Vector2f(std::cos(a), std::sin(a)));
  }
  return scan;
}

void requireSameGrid(const OccupancyGrid& a, const OccupancyGrid& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  REQUIRE(a.origin_x_m == b.origin_x_m);
  REQUIRE(a.origin_y_m == b.origin_y_m);
  REQUIRE(a.resolution_m == b.resolution_m);
  size_t num_different = 0;
  size_t num_known = 0;
  for (size_t i = 0; i < a.cells.size(); ++i) {
    num_different += a.cells[i] != b.cells[i];
    num_known += a.cells[i] >= 0;
  }
  CHECK(num_known > 0);
  REQUIRE(num_different == 0);
}

}  // namespace

TEST_CASE("incremental rendering equals the full render cell for cell") {
  const double resolution_m = 0.05;
  IncrementalOccupancyRenderer renderer(resolution_m);
  std::vector<std::shared_ptr<Submap>> all;
  std::vector<Pose2> poses;
  // Placements walk right and up (the map grows without moving its corner, the cache is
  // re-laid out), then left and down (the corner moves, the cache restarts); the odd yaws
  // make overlapping cells sum several submaps' log-odds.
  const std::vector<Pose2> placements = {Pose2(0.0, 0.0, 0.0),     Pose2(0.7, 0.2, 0.3),   Pose2(1.5, 0.9, 0.7),
                                         Pose2(2.1, 1.8, -0.4),    Pose2(1.2, 2.5, 1.9),   Pose2(-0.8, 1.1, 2.6),
                                         Pose2(-1.3, -0.9, -2.2),  Pose2(0.4, -1.6, 0.05), Pose2(1.9, -0.3, -1.1),
                                         Pose2(2.8, 0.6, 3.0)};
  int num_cached_renders = 0;
  bool optimized = false;
  for (size_t n = 0; n < placements.size(); ++n) {
    all.push_back(std::make_shared<Submap>(static_cast<int>(n), Pose2(), ProbabilityGridOptions{}));
    poses.push_back(placements[n]);
    // Two active submaps as in ActiveSubmaps: the older one finishes once the newest is added.
    for (int k = 0; k < 3; ++k) {
      const RangeData scan = ringScan(Eigen::Vector2f(0.1f * k, -0.05f * k), 0.6f + 0.15f * k, 0.1f * k + 0.05f * n);
      for (size_t s = all.size() >= 2 ? all.size() - 2 : 0; s < all.size(); ++s) {
        if (!all[s]->finished()) all[s]->insert(scan, true);
      }
      std::vector<std::shared_ptr<const Submap>> submaps(all.begin(), all.end());
      requireSameGrid(renderer.render(submaps, poses), renderOccupancyGrid(submaps, poses, resolution_m));
      num_cached_renders += renderer.numCachedSubmaps() > 0;
    }
    if (all.size() >= 2 && !all[all.size() - 2]->finished()) all[all.size() - 2]->finish();
    if (n == 5) {
      // An optimisation: every pose moves a little (the cache restarts) ...
      for (Pose2& pose : poses) pose = Pose2(0.01, -0.02, 0.003) * pose;
      optimized = true;
    } else if (n == 7) {
      // ... one that moves only the active submap, by one ulp ...
      Pose2& pose = poses.back();
      pose = Pose2(std::nextafter(pose.x(), 10.0), pose.y(), pose.yaw());
    } else if (n == 8) {
      // ... and one that moves a finished submap inside the map (the corner stays: the
      // cache must restart all the same).
      poses[3] = Pose2(0.03, 0.02, 0.01) * poses[3];
    }
    std::vector<std::shared_ptr<const Submap>> submaps(all.begin(), all.end());
    requireSameGrid(renderer.render(submaps, poses), renderOccupancyGrid(submaps, poses, resolution_m));
  }
  // The last render: every submap finished, all from the cache.
  all.back()->finish();
  std::vector<std::shared_ptr<const Submap>> submaps(all.begin(), all.end());
  requireSameGrid(renderer.render(submaps, poses), renderOccupancyGrid(submaps, poses, resolution_m));
  CHECK(renderer.numCachedSubmaps() == static_cast<int>(all.size()));
  CHECK(optimized);
  CHECK(num_cached_renders > 10);
}

}  // namespace cairn::mapping
