#include "mapping/ray_casting.h"

#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("ray casting marks the hit occupied and the ray free") {
  ProbabilityGrid grid(ProbabilityGridOptions{}, Eigen::Vector2f::Zero(), 10);
  RangeData scan;
  scan.returns = {{2.02f, 0.02f}};
  scan.misses = {{0.02f, -1.02f}};
  insertRangeData(scan, true, &grid);
  CHECK(grid.probability(grid.cellIndex({2.02f, 0.02f})) == Approx(0.55));
  CHECK(grid.probability(grid.cellIndex({1.0f, 0.02f})) == Approx(0.49));
  CHECK(grid.probability(grid.cellIndex({0.02f, 0.02f})) == Approx(0.49));
  CHECK(grid.probability(grid.cellIndex({0.02f, -1.02f})) == Approx(0.49));  // a miss clears its end too
  CHECK_FALSE(grid.isKnown(grid.cellIndex({1.0f, 1.0f})));
  CHECK_FALSE(grid.isKnown(grid.cellIndex({2.2f, 0.02f})));
}

TEST_CASE("ray casting without free space marks only hits") {
  ProbabilityGrid grid(ProbabilityGridOptions{}, Eigen::Vector2f::Zero(), 10);
  RangeData scan;
  scan.returns = {{1.02f, 1.02f}};
  insertRangeData(scan, false, &grid);
  CHECK(grid.isKnown(grid.cellIndex({1.02f, 1.02f})));
  CHECK_FALSE(grid.isKnown(grid.cellIndex({0.5f, 0.5f})));
}

TEST_CASE("traced cells connect both ends without gaps") {
  std::vector<int> cells;
  traceCells({0, 0}, {5, 2}, 100, [&](int index) { cells.push_back(index); });
  REQUIRE(cells.size() == 5);
  CHECK(cells.front() == 0);
  for (size_t k = 1; k < cells.size(); ++k) {
    const int dx = cells[k] % 100 - cells[k - 1] % 100;
    const int dy = cells[k] / 100 - cells[k - 1] / 100;
    CHECK(std::abs(dx) <= 1);
    CHECK(std::abs(dy) <= 1);
  }
}

}  // namespace cairn::mapping
