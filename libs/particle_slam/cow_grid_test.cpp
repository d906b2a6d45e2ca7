#include "particle_slam/cow_grid.h"

#include <cmath>
#include <set>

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

namespace cairn::particle_slam {

TEST_CASE("90 particles on a 100 m x 100 m map at 0.05 m share it: each pays only for the tiles it changed") {
  // One map whose known cells cover 100 m x 100 m: scans of 8 m from poses 10 m apart.
  CowGrid parent(0.05);
  mapping::RangeData scan;
  for (int k = 0; k < 180; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 180;
    scan.returns.push_back(Eigen::Vector2f(static_cast<float>(8.0 * std::cos(a)), static_cast<float>(8.0 * std::sin(a))));
  }
  for (double x = 5.0; x < 100.0; x += 10.0) {
    for (double y = 5.0; y < 100.0; y += 10.0) {
      parent.insertScan(mapping::transformRangeData(scan, Pose2(x, y, 0.0)), 30.0);
    }
  }
  const mapping::OccupancyGrid grid = parent.toOccupancyGrid();
  CHECK(grid.width * grid.resolution_m > 95.0);
  CHECK(grid.height * grid.resolution_m > 95.0);
  const double tile_mb = sizeof(CowGrid::Tile) / (1024.0 * 1024.0);
  const double full_map_mb = parent.numTiles() * tile_mb;
  // 90 particles, each adding its own 8 m scan somewhere else in the map.
  std::vector<CowGrid> particles(90, parent);
  for (size_t i = 0; i < particles.size(); ++i) {
    const double x = 10.0 + static_cast<double>(i % 9) * 10.0, y = 10.0 + static_cast<double>(i / 9) * 8.0;
    particles[i].insertScan(mapping::transformRangeData(scan, Pose2(x, y, 0.1 * i)), 30.0);
  }
  std::set<const CowGrid::Tile*> tiles;
  for (const CowGrid& p : particles) p.collectTiles(&tiles);
  const double shared_mb = static_cast<double>(tiles.size()) * tile_mb;
  INFO("one full map " << full_map_mb << " MB; 90 particles " << shared_mb << " MB; 90 copies would be "
                       << 90 * full_map_mb << " MB");
  CHECK(full_map_mb > 40.0);  // 2000 x 2000 cells of 12 bytes
  CHECK(shared_mb < 4.0 * full_map_mb);  // each particle's own scan copies about 1 MB of tiles
  CHECK(shared_mb < 0.05 * 90 * full_map_mb);
}

}  // namespace cairn::particle_slam
