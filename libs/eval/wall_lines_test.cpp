#include "eval/wall_lines.h"

#include <cmath>

#include "eval/map_test_support.h"
#include "testing/catch.h"

using namespace cairn;
using namespace cairn::eval;
using namespace cairn::eval::testing;

namespace {

core::GridMap freeMap() {
  core::GridMap map = unknownMap(120, 80);
  fillRect(map, {0, 0}, {119, 79}, 0);
  return map;
}

}  // namespace

TEST_CASE("a straight one-cell-thick wall is one wall of its length with straightness 0") {
  core::GridMap map = freeMap();
  drawLine(map, {10, 30}, {89, 30});
  const auto walls = extractWalls(map, {});
  REQUIRE(walls.size() == 1);
  CHECK(walls[0].cells.size() == 80);
  CHECK(walls[0].length(0.05) == Approx(4.0));
  CHECK(walls[0].rms_m == Approx(0).margin(1e-9));
  CHECK(angleBetweenRad(walls[0].direction, {1, 0}) == Approx(0).margin(1e-9));
  CHECK(walls[0].centroid.y() == Approx(30.5 * 0.05));
}

TEST_CASE("a tilted wall has the known slope and the RMS of its staircase") {
  core::GridMap map = freeMap();
  drawLine(map, {10, 10}, {90, 20});  // slope 1/8
  const auto walls = extractWalls(map, {});
  REQUIRE(walls.size() == 1);
  CHECK(walls[0].angleRad() == Approx(std::atan2(10.0, 80.0)).margin(0.2 * M_PI / 180));
  // A rasterised line's cells sit within half a cell of it: RMS at most 1/sqrt(12) cell.
  CHECK(walls[0].rms_m < 0.05 / std::sqrt(12.0) + 1e-3);
  CHECK(walls[0].rms_m > 0.0);
}

TEST_CASE("a two-cell-thick wall is one wall with straightness half a cell") {
  core::GridMap map = freeMap();
  drawLine(map, {10, 30}, {89, 30});
  drawLine(map, {10, 31}, {89, 31});
  const auto walls = extractWalls(map, {});
  REQUIRE(walls.size() == 1);
  CHECK(walls[0].cells.size() == 160);
  CHECK(walls[0].rms_m == Approx(0.025));
}

TEST_CASE("a doorway wider than the largest gap splits a wall, a narrower gap does not") {
  core::GridMap map = freeMap();
  drawLine(map, {10, 30}, {40, 30});
  drawLine(map, {57, 30}, {89, 30});  // a 16-cell (0.8 m) doorway
  drawLine(map, {10, 60}, {40, 60});
  drawLine(map, {43, 60}, {89, 60});  // a 2-cell gap
  const auto walls = extractWalls(map, {});
  REQUIRE(walls.size() == 3);
  int door = 0;
  for (const auto& w : walls) door += w.centroid.y() < 2.0;
  CHECK(door == 2);
}

TEST_CASE("scattered cells and runs shorter than min_length_m are no walls") {
  core::GridMap map = freeMap();
  // No five of these within a cell of one line, so Hough sees no line in them.
  for (int i = 0; i < 20; ++i) map.cells[static_cast<size_t>((i * i * 5 + 3 * i) % 80 * 120 + (17 * i) % 120)] = 100;
  drawLine(map, {10, 70}, {15, 70});  // 0.3 m
  CHECK(extractWalls(map, {}).empty());
  CHECK(extractWalls(map, {0.25, 1.0, 3.0}).size() == 1);
}

TEST_CASE("the walls of a room are its four sides, axis-aligned") {
  const core::GridMap map = room();
  const auto walls = extractWalls(map, {});
  REQUIRE(walls.size() == 4);
  for (const auto& w : walls) {
    const double to_axis = std::min(angleBetweenRad(w.direction, {1, 0}), angleBetweenRad(w.direction, {0, 1}));
    CHECK(to_axis == Approx(0).margin(1e-3));
    // The first walls found take the corner cells of the others, one cell off their line.
    CHECK(w.rms_m < 0.01);
  }
}

TEST_CASE("wall options outside their ranges are refused with the reason") {
  std::string error;
  CHECK_FALSE(WallOptions{0.0, 1.0, 3.0}.isValid(&error));
  CHECK(error.find("min_length_m") != std::string::npos);
  CHECK_FALSE(WallOptions{0.5, NAN, 3.0}.isValid(&error));
  CHECK_FALSE(WallOptions{0.5, 1.0, 0.0}.isValid(&error));
  CHECK(WallOptions{}.isValid(&error));
}
