#include "mapping/precomputation_grid.h"

#include <random>

#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("precomputation grids hold the maximum over their window") {
  ProbabilityGrid grid(ProbabilityGridOptions{}, Eigen::Vector2f::Zero(), 20);
  std::mt19937 rng(7);
  grid.startUpdate();
  for (int k = 0; k < 60; ++k) {
    const int index = static_cast<int>(rng() % (grid.width() * grid.height()));
    for (int hits = 0; hits < static_cast<int>(rng() % 5); ++hits) {
      grid.applyHit(index);
      grid.startUpdate();
    }
  }
  const PrecomputationGrid base(grid, 1);
  for (int width : {2, 4, 8}) {
    const PrecomputationGrid bounds(grid, width);
    for (int y = -width + 1; y < grid.height(); ++y) {
      for (int x = -width + 1; x < grid.width(); ++x) {
        int expected = 0;
        for (int dy = 0; dy < width; ++dy) {
          for (int dx = 0; dx < width; ++dx) expected = std::max(expected, base.value(x + dx, y + dy));
        }
        REQUIRE(bounds.value(x, y) == expected);
      }
    }
  }
  CHECK(base.value(-1, 0) == 0);
  CHECK(base.toScore(255, 1) == Approx(0.9));
}

}  // namespace cairn::mapping
