#include "eval/occupancy_match.h"

#include "eval/map_test_support.h"
#include "testing/catch.h"

using namespace cairn;
using namespace cairn::eval;
using namespace cairn::eval::testing;

namespace {

// Two vertical walls, 40 cells long, in free space: a shift along x moves every cell.
core::GridMap twoWalls(int shift_x = 0) {
  core::GridMap map = unknownMap(100, 60);
  fillRect(map, {5, 5}, {94, 54}, 0);
  drawLine(map, {20 + shift_x, 10}, {20 + shift_x, 49});
  drawLine(map, {79 + shift_x, 10}, {79 + shift_x, 49});
  return map;
}

}  // namespace

TEST_CASE("a map scored against itself has precision and recall 1 and no error") {
  const core::GridMap map = room();
  const auto m = matchOccupied(map, map, Pose2(), 0.05);
  CHECK(m.map_occupied == 2 * 101 + 2 * 59);
  CHECK(m.precision() == 1.0);
  CHECK(m.recall() == 1.0);
  CHECK(m.observedRecall() == 1.0);
  CHECK(m.f1() == 1.0);
  CHECK(m.mean_error_m == 0.0);
}

TEST_CASE("a map shifted by k cells keeps its walls within a tolerance of k cells and loses them beyond") {
  const core::GridMap truth = twoWalls();
  for (const int k : {1, 2, 3}) {
    const core::GridMap shifted = twoWalls(k);
    const auto within = matchOccupied(shifted, truth, Pose2(), k * 0.05);
    CHECK(within.precision() == 1.0);
    CHECK(within.recall() == 1.0);
    CHECK(within.mean_error_m == Approx(k * 0.05));
    const auto beyond = matchOccupied(shifted, truth, Pose2(), (k - 0.5) * 0.05);
    CHECK(beyond.precision() == 0.0);
    CHECK(beyond.recall() == 0.0);
  }
}

TEST_CASE("the map's frame in the truth's, from YAML origins or a given pose, puts a shifted map back") {
  const core::GridMap truth = twoWalls();
  core::GridMap moved = twoWalls(3);
  moved.origin_x_m = -3 * 0.05;  // the cells moved, the world did not
  CHECK(matchOccupied(moved, truth, Pose2(), 0.01).precision() == 1.0);
  const core::GridMap shifted = twoWalls(3);
  const auto m = matchOccupied(shifted, truth, Pose2(-0.15, 0, 0), 0.01);
  CHECK(m.precision() == 1.0);
  CHECK(m.recall() == 1.0);
  // Turned by 180 deg about the map's centre, the two walls swap places.
  const Eigen::Vector2d c = truth.center();
  const Pose2 T_truth_map = Pose2(c, 0) * Pose2(0, 0, M_PI) * Pose2(-c, 0);
  CHECK(matchOccupied(truth, truth, T_truth_map, 0.06).precision() == 1.0);
}

TEST_CASE("walls the map never saw count against recall but not against the observed recall") {
  const core::GridMap truth = twoWalls();
  core::GridMap half = twoWalls();
  fillRect(half, {45, 0}, {99, 59}, -1);  // the right wall and its side unknown
  const auto m = matchOccupied(half, truth, Pose2(), 0.1);
  CHECK(m.precision() == 1.0);
  CHECK(m.recall() == Approx(0.5));
  CHECK(m.truth_observed == 40);
  CHECK(m.observedRecall() == 1.0);
  CHECK(m.f1() == Approx(2 * 0.5 / 1.5));
}

TEST_CASE("a map with no walls has precision and recall 0, not a division by zero") {
  core::GridMap empty = unknownMap(50, 50);
  const auto m = matchOccupied(empty, twoWalls(), Pose2(), 0.1);
  CHECK(m.map_occupied == 0);
  CHECK(m.precision() == 0.0);
  CHECK(m.recall() == 0.0);
  CHECK(m.f1() == 0.0);
}
