#include "mapping/probability_grid.h"

#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("probability grid updates odds once per update and clamps") {
  ProbabilityGrid grid(ProbabilityGridOptions{}, Eigen::Vector2f::Zero(), 10);
  const Eigen::Array2i cell = grid.cellIndex({0.02f, 0.02f});
  CHECK_FALSE(grid.isKnown(cell));
  CHECK(grid.probability(cell) == Approx(0.1));  // unknown reads as min probability
  grid.startUpdate();
  CHECK(grid.applyHit(grid.flatIndex(cell)));
  CHECK_FALSE(grid.applyHit(grid.flatIndex(cell)));
  CHECK(grid.probability(cell) == Approx(0.55));
  grid.startUpdate();
  grid.applyHit(grid.flatIndex(cell));
  // odds(0.55)^2 = 1.4938 -> p = 0.599
  CHECK(grid.probability(cell) == Approx(0.5990).epsilon(1e-3));
  for (int i = 0; i < 100; ++i) {
    grid.startUpdate();
    grid.applyHit(grid.flatIndex(cell));
  }
  CHECK(grid.probability(cell) == Approx(0.9));
  for (int i = 0; i < 1000; ++i) {
    grid.startUpdate();
    grid.applyMiss(grid.flatIndex(cell));
  }
  CHECK(grid.probability(cell) == Approx(0.1));
}

TEST_CASE("probability grid grows and keeps its cells in place") {
  ProbabilityGrid grid(ProbabilityGridOptions{}, Eigen::Vector2f::Zero(), 10);
  const Eigen::Vector2f point(0.12f, -0.07f);
  grid.startUpdate();
  grid.applyHit(grid.flatIndex(grid.cellIndex(point)));
  grid.growToInclude({-3.f, -1.f}, {0.f, 7.f});
  CHECK(grid.contains(grid.cellIndex({-3.f, -1.f})));
  CHECK(grid.contains(grid.cellIndex({0.f, 7.f})));
  CHECK(grid.probability(grid.cellIndex(point)) == Approx(0.55));
  Eigen::Array2i lo, hi;
  REQUIRE(grid.knownBounds(&lo, &hi));
  CHECK((lo == grid.cellIndex(point)).all());
  CHECK((hi == lo).all());
  CHECK((grid.cellCenter(lo) - point).norm() < 0.036f);
}

TEST_CASE("probability grid crops to its known cells and keeps them in place") {
  ProbabilityGrid grid(ProbabilityGridOptions{}, Eigen::Vector2f::Zero(), 100);
  grid.startUpdate();
  for (const Eigen::Vector2f& p : {Eigen::Vector2f(0.52f, 0.13f), Eigen::Vector2f(-0.33f, 0.91f)}) {
    grid.applyHit(grid.flatIndex(grid.cellIndex(p)));
  }
  grid.cropToKnown(1);
  CHECK(grid.width() == 20);   // cells 43..60 in x, plus one each side
  CHECK(grid.height() == 19);  // cells 52..68 in y, plus one each side
  CHECK(grid.probability(grid.cellIndex({0.52f, 0.13f})) == Approx(0.55));
  CHECK(grid.probability(grid.cellIndex({-0.33f, 0.91f})) == Approx(0.55));
  CHECK_FALSE(grid.isKnown(grid.cellIndex({0.1f, 0.5f})));
}

}  // namespace cairn::mapping
