#include "planning/path_tracker.h"

#include "planning/test_grids.h"
#include "testing/catch.h"

namespace cairn::planning {

TEST_CASE("the tracker follows progress, measures deviation and finds the look-ahead point") {
  PathTracker tracker({{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}});
  tracker.update({1.0, 0.1});
  CHECK(tracker.deviation() == Approx(0.1).margin(1e-9));
  CHECK(tracker.remaining() == Approx(3.0).margin(0.051));
  CHECK(tracker.lookahead(0.5).isApprox(Eigen::Vector2d(1.5, 0.0), 0.06));
  CHECK(tracker.lookahead(2.0).isApprox(Eigen::Vector2d(2.0, 1.0), 0.06));
  CHECK(tracker.lookahead(10.0) == tracker.goal());
  // Progress does not jump back to the start when the robot comes near it again.
  tracker.update({0.0, 0.0});
  CHECK(tracker.remaining() < 3.1);
  CHECK(distanceToPath({{0.0, 0.0}, {2.0, 0.0}}, {1.0, -0.3}) == Approx(0.3));
}

TEST_CASE("the tracker sees a blocked stretch ahead") {
  Costmap costmap(test::boxGrid(), CostmapOptions{});
  PathTracker tracker({{1.0, 2.0}, {5.0, 2.0}});
  tracker.update({1.0, 2.0});
  CHECK_FALSE(tracker.blocked(costmap, 2.0));
  costmap.addObstacles({{4.0, 2.0}});
  CHECK_FALSE(tracker.blocked(costmap, 2.0));  // beyond the horizon
  CHECK(tracker.blocked(costmap, 3.5));
}

}  // namespace cairn::planning
