#include "core/grid_map.h"

#include <cmath>
#include <string>

#include "testing/catch.h"

namespace cairn::core {
namespace {

GridMap twoByThree() {
  GridMap grid;
  grid.width = 2;
  grid.height = 3;
  grid.resolution_m = 0.5;
  grid.origin_x_m = -1.0;
  grid.origin_y_m = 2.0;
  grid.cells = {0, 1, 2, 3, 4, 100};
  return grid;
}

TEST_CASE("a grid map's cells are row-major from the bottom row, the origin at cell (0, 0)'s corner") {
  const GridMap grid = twoByThree();
  CHECK(grid.at(1, 0) == 1);
  CHECK(grid.at(0, 2) == 4);
  CHECK((grid.cellOf(-0.9, 2.1) == Eigen::Array2i(0, 0)).all());
  CHECK((grid.cellOf(-0.4, 3.4) == Eigen::Array2i(1, 2)).all());
  CHECK((grid.cellOf(-1.1, 2.0) == Eigen::Array2i(-1, 0)).all());  // left of the grid
  CHECK(grid.cellCenter(1, 2).isApprox(Eigen::Vector2d(-0.25, 3.25)));
  CHECK(grid.center().isApprox(Eigen::Vector2d(-0.5, 2.75)));
  CHECK(grid.contains(1, 2));
  CHECK_FALSE(grid.contains(2, 0));
  CHECK_FALSE(grid.contains(0, -1));
  CHECK_FALSE(grid.empty());
  CHECK(GridMap().empty());
}

TEST_CASE("grid maps with inconsistent sizes, geometry or values are invalid, with the reason") {
  std::string error;
  CHECK(GridMap().isValid(&error));  // empty is valid
  GridMap grid = twoByThree();
  CHECK(grid.isValid(&error));
  grid.cells.pop_back();
  CHECK_FALSE(grid.isValid(&error));
  CHECK(error == "the grid has 5 cells for 2 x 3");
  grid = twoByThree();
  grid.cells[0] = -2;
  CHECK_FALSE(grid.isValid(&error));
  CHECK(error == "cell value -2 outside -1..100");
  grid = twoByThree();
  grid.resolution_m = 0.0;
  CHECK_FALSE(grid.isValid(&error));
  grid = twoByThree();
  grid.origin_y_m = std::nan("");
  CHECK_FALSE(grid.isValid(&error));
  grid = GridMap();
  grid.width = -1;
  CHECK_FALSE(grid.isValid(&error));
}

TEST_CASE("grid maps compare equal only with the same layout and cells") {
  const GridMap a = twoByThree();
  GridMap b = a;
  CHECK(a == b);
  b.origin_x_m += 1e-12;
  CHECK(a != b);
  b = a;
  b.cells[3] = -1;
  CHECK(a != b);
}

}  // namespace
}  // namespace cairn::core
