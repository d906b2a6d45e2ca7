#include "eval/wall_pairs.h"

#include <cmath>

#include "eval/map_test_support.h"
#include "testing/catch.h"

using namespace cairn;
using namespace cairn::eval;
using namespace cairn::eval::testing;

namespace {

std::vector<WallPair> pairsOf(const core::GridMap& map, const WallPairOptions& options = {}) {
  return findWallPairs(map, extractWalls(map, {}), options);
}

}  // namespace

TEST_CASE("a corridor's walls are opposite walls, and their angle is the corridor's parallelism") {
  core::GridMap map = unknownMap(120, 60);
  fillRect(map, {10, 20}, {109, 42}, 0);
  drawLine(map, {10, 20}, {109, 20});
  drawLine(map, {10, 40}, {109, 42});  // 2 cells over 99: 1.16 deg
  const auto pairs = pairsOf(map);
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].kind == PairKind::kOpposite);
  CHECK(pairs[0].angle_deg == Approx(std::atan2(2.0, 99.0) * 180 / M_PI).margin(0.15));
  CHECK(pairs[0].separation_m == Approx(21 * 0.05).margin(0.05));
  CHECK(pairs[0].seen_between == 1.0);
}

TEST_CASE("a wall seen twice, three cells apart with free space between, is a doubled wall") {
  core::GridMap map = unknownMap(120, 60);
  fillRect(map, {10, 5}, {109, 33}, 0);  // the robot's side, and between the lines
  drawLine(map, {10, 30}, {109, 30});
  drawLine(map, {20, 33}, {99, 33});
  const auto pairs = pairsOf(map);
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].kind == PairKind::kDoubled);
  CHECK(pairs[0].separation_m == Approx(0.15));
  CHECK(pairs[0].overlap_m == Approx(4.0));
  CHECK(pairs[0].middle.y() == Approx(32.0 * 0.05));
}

TEST_CASE("the two faces of a thick wall, with unknown between them, are no doubled wall") {
  core::GridMap map = unknownMap(120, 60);
  fillRect(map, {10, 5}, {109, 29}, 0);
  fillRect(map, {10, 34}, {109, 55}, 0);
  drawLine(map, {10, 30}, {109, 30});
  drawLine(map, {10, 33}, {109, 33});
  CHECK(pairsOf(map).empty());
}

TEST_CASE("lines closer than min_blur_cells are one thick wall, farther than max_blur_m opposite walls") {
  core::GridMap map = unknownMap(120, 60);
  fillRect(map, {10, 5}, {109, 55}, 0);
  drawLine(map, {10, 30}, {109, 30});
  drawLine(map, {10, 33}, {109, 33});
  WallPairOptions options;
  options.min_blur_cells = 4;
  CHECK(pairsOf(map, options).empty());
  options.min_blur_cells = 2;
  options.max_blur_m = 0.1;
  const auto pairs = pairsOf(map, options);
  REQUIRE(pairs.size() == 1);
  CHECK(pairs[0].kind == PairKind::kOpposite);
}

TEST_CASE("only neighbouring walls pair: a line between two others splits them") {
  core::GridMap map = unknownMap(120, 60);
  fillRect(map, {10, 5}, {109, 55}, 0);
  drawLine(map, {10, 10}, {109, 10});
  drawLine(map, {10, 30}, {109, 30});
  drawLine(map, {10, 50}, {109, 50});
  const auto pairs = pairsOf(map);
  REQUIRE(pairs.size() == 2);
  for (const auto& p : pairs) CHECK(p.separation_m == Approx(1.0));
}

TEST_CASE("perpendicular and non-overlapping walls do not pair") {
  core::GridMap map = unknownMap(120, 60);
  fillRect(map, {5, 5}, {114, 55}, 0);
  drawLine(map, {10, 30}, {50, 30});
  drawLine(map, {70, 33}, {109, 33});  // parallel, 3 cells off, but beside it
  drawLine(map, {60, 5}, {60, 25});    // perpendicular
  CHECK(pairsOf(map).empty());
}

TEST_CASE("wall pair options outside their ranges are refused with the reason") {
  std::string error;
  WallPairOptions o;
  CHECK(o.isValid(&error));
  o.max_opposite_m = 0.2;
  CHECK_FALSE(o.isValid(&error));
  CHECK(error.find("max_opposite_m") != std::string::npos);
  o = {};
  o.max_angle_deg = 60;
  CHECK_FALSE(o.isValid(&error));
}
