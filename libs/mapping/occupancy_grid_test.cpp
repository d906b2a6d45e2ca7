#include "mapping/occupancy_grid.h"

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
    const int cx = static_cast<int>(std::floor((x - map.T_map_origin.x()) / map.resolution_m));
    const int cy = static_cast<int>(std::floor((y - map.T_map_origin.y()) / map.resolution_m));
    return static_cast<int>(map.at(cx, cy));
  };
  CHECK(valueAt(1.01, 0.01) > 70);
  CHECK(valueAt(-0.01, 1.01) > 70);
  CHECK(valueAt(0.5, 0.01) < 50);
  CHECK(valueAt(0.5, 0.01) >= 0);
  CHECK(valueAt(0.7, 0.7) == -1);
  // The box of known cells: the rotated ray runs along x in [-0.05, 0), the first along y in [0, 0.05).
  CHECK(map.T_map_origin.x() == Approx(-0.05).margin(1e-6));
  CHECK(map.T_map_origin.y() == Approx(0.0).margin(1e-6));
}

}  // namespace cairn::mapping
