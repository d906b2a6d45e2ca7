#include "planning/path_smoothing.h"

#include "planning/test_grids.h"
#include "testing/catch.h"

namespace cairn::planning {

TEST_CASE("shortcuts drop needless vertices but never cut through a wall") {
  const Costmap costmap(test::withWall(test::boxGrid(), 30, 0, 27), CostmapOptions{});
  GlobalPlannerOptions options;
  const Traversability traversable(costmap, options, {1.0, 1.0}, {5.0, 1.0});
  const Path2 zigzag{{1.0, 1.0}, {1.5, 1.0}, {2.0, 1.0}, {2.0, 3.3}, {4.0, 3.3}, {4.0, 1.0}, {5.0, 1.0}};
  const Path2 shorter = shortcutPath(zigzag, traversable, options.cost_weight);
  CHECK(shorter.size() < zigzag.size());
  CHECK(pathLength(shorter) <= pathLength(zigzag));
  CHECK(costmap.maxCostOnSegment(shorter.front(), shorter.back()) == Costmap::kLethal);  // through the wall
  for (size_t i = 1; i < shorter.size(); ++i) CHECK(costmap.maxCostOnSegment(shorter[i - 1], shorter[i]) < Costmap::kInscribed);
}

TEST_CASE("smoothing rounds a corner and densifying keeps the shape") {
  const Costmap costmap(test::boxGrid(), CostmapOptions{});
  GlobalPlannerOptions options;
  const Traversability traversable(costmap, options, {1.0, 1.0}, {3.0, 3.0});
  const Path2 corner{{1.0, 1.0}, {3.0, 1.0}, {3.0, 3.0}};
  const Path2 smooth = smoothPath(corner, traversable, 2);
  CHECK(smooth.size() > corner.size());
  CHECK(pathLength(smooth) < pathLength(corner));
  CHECK(smooth.front() == corner.front());
  CHECK(smooth.back() == corner.back());
  const Path2 dense = densifyPath(corner, 0.1);
  CHECK(dense.size() == 41);
  CHECK(pathLength(dense) == Approx(4.0));
}

}  // namespace cairn::planning
