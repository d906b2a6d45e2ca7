#include "particle_slam/cow_grid.h"

#include "testing/catch.h"

namespace cairn::particle_slam {

TEST_CASE("a copied grid shares its tiles until one side writes, and writes do not leak") {
  CowGrid a(0.05);
  a.mutableCell(3, 4).hits = 7;
  a.mutableCell(100, -50).hits = 2;  // another tile
  CowGrid b = a;
  CHECK(a.tileAt(3, 4) == b.tileAt(3, 4));
  CHECK(a.numExclusiveTiles() == 0);
  b.mutableCell(3, 4).hits = 9;
  CHECK(a.cell(3, 4).hits == 7);
  CHECK(b.cell(3, 4).hits == 9);
  CHECK(a.tileAt(3, 4) != b.tileAt(3, 4));
  CHECK(a.tileAt(100, -50) == b.tileAt(100, -50));  // the untouched tile stays shared
  CHECK(b.numExclusiveTiles() == 1);
  // A write far outside grows b only.
  b.mutableCell(-5000, 7000).visits = 1;
  CHECK_FALSE(a.cell(-5000, 7000).known());
  CHECK(b.cell(-5000, 7000).known());
  CHECK(b.cell(3, 4).hits == 9);
  CHECK(b.cell(100, -50).hits == 2);
}

TEST_CASE("inserting a scan visits the cells along each beam and hits its end cell at the mean point") {
  CowGrid grid(0.1);
  mapping::RangeData scan;
  scan.origin = {0.05f, 0.05f};
  scan.returns = {{1.02f, 0.05f}, {0.05f, 50.0f}};
  grid.insertScan(scan, 3.0);
  const Cell& end = grid.cell(10, 0);
  CHECK(end.hits == 1);
  CHECK(end.visits == 1);
  CHECK(end.sum_dx == Approx(1.02 - 1.05).margin(1e-5));
  CHECK(grid.cell(0, 0).visits == 2);  // both beams start there
  for (int x = 1; x < 10; ++x) {
    CHECK(grid.cell(x, 0).hits == 0);
    CHECK(grid.cell(x, 0).visits == 1);
  }
  // The long beam is cut at 3 m and clears space only.
  CHECK(grid.cell(0, 30).visits == 1);
  CHECK(grid.cell(0, 30).hits == 0);
  CHECK_FALSE(grid.cell(0, 31).known());
  const mapping::OccupancyGrid map = grid.toOccupancyGrid();
  CHECK(map.width == 11);
  CHECK(map.height == 31);
  CHECK(map.at(10, 0) == 100);
  CHECK(map.at(5, 0) == 0);
  CHECK(map.at(5, 5) == -1);
}

}  // namespace cairn::particle_slam
