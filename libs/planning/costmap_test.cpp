#include "planning/costmap.h"

#include <cmath>

#include "planning/test_grids.h"
#include "testing/catch.h"

namespace cairn::planning {

TEST_CASE("costmap marks walls lethal, the robot radius inscribed and a band that decays") {
  CostmapOptions options;  // robot 0.2 m, inflation 0.6 m
  const Costmap costmap(test::boxGrid(), options);
  CHECK(costmap.cost(0, 10) == Costmap::kLethal);
  CHECK(costmap.cost(2, 10) == Costmap::kInscribed);  // 0.2 m from the wall cell
  const uint8_t near = costmap.cost(3, 20), mid = costmap.cost(5, 20), far = costmap.cost(30, 20);
  CHECK(near < Costmap::kInscribed);
  CHECK(near > mid);
  CHECK(mid > 0);
  CHECK(far == 0);
}

TEST_CASE("costmap applies the unknown-space policy") {
  auto grid = test::boxGrid();
  grid.cells[static_cast<size_t>(20 * grid.width + 30)] = -1;
  CostmapOptions options;
  options.unknown_policy = "lethal";
  CHECK(Costmap(grid, options).cost(30, 20) == Costmap::kLethal);
  options.unknown_policy = "free";
  CHECK(Costmap(grid, options).cost(30, 20) == 0);
}

TEST_CASE("costmap adds scan obstacles with their inflation and knows its bounds") {
  Costmap costmap(test::boxGrid(), CostmapOptions{});
  costmap.addObstacles({{3.05, 2.05}, {100.0, 100.0}, {std::nan(""), 0.0}});
  CHECK(costmap.costAt({3.05, 2.05}) == Costmap::kLethal);
  CHECK(costmap.costAt({3.15, 2.05}) == Costmap::kInscribed);
  CHECK(costmap.costAt({-1.0, 1.0}) == Costmap::kLethal);  // outside
  CHECK_FALSE(costmap.inside({6.0, 1.0}));
  CHECK(costmap.inside({5.99, 3.99}));
  CHECK(costmap.maxCostOnSegment({1.0, 2.05}, {5.0, 2.05}) == Costmap::kLethal);
  CHECK(costmap.maxCostOnSegment({1.0, 1.0}, {5.0, 1.0}) == 0);
}

TEST_CASE("an empty grid gives an empty costmap") {
  const Costmap costmap(OccupancyGrid{}, CostmapOptions{});
  CHECK(costmap.empty());
  CHECK_FALSE(costmap.inside({0.0, 0.0}));
}

}  // namespace cairn::planning
