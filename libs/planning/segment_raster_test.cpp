#include "planning/segment_raster.h"

#include "testing/catch.h"

namespace cairn::planning {

TEST_CASE("segments rasterize into the cells they cross, with a margin around them") {
  const OccupancyGrid grid = rasterizeSegments({{{0.0, 0.0}, {2.0, 0.0}}, {{2.0, 0.0}, {2.0, 1.0}}}, 0.1, 0.5);
  CHECK(grid.origin_x_m == Approx(-0.5));
  CHECK(grid.width == 30);
  CHECK(grid.height == 20);
  const auto at = [&](double x, double y) {
    return grid.cells[static_cast<size_t>(static_cast<int>((y + 0.5) / 0.1) * grid.width + static_cast<int>((x + 0.5) / 0.1))];
  };
  CHECK(at(1.0, 0.02) == 100);
  CHECK(at(2.02, 0.5) == 100);
  CHECK(at(1.0, 0.5) == 0);
  CHECK(rasterizeSegments({}, 0.1, 1.0).empty());
}

}  // namespace cairn::planning
