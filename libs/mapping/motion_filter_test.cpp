#include "mapping/motion_filter.h"

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::mapping {

TEST_CASE("motion filter passes on distance, angle and time") {
  MotionFilter filter(MotionFilterOptions{});
  CHECK_FALSE(filter.isSimilar(0, Pose2()));
  CHECK(filter.isSimilar(100000, Pose2(0.1, 0.0, 0.0)));
  CHECK_FALSE(filter.isSimilar(200000, Pose2(0.25, 0.0, 0.0)));
  CHECK(filter.isSimilar(300000, Pose2(0.25, 0.0, degToRad(0.5))));
  CHECK_FALSE(filter.isSimilar(400000, Pose2(0.25, 0.0, degToRad(1.5))));
  CHECK_FALSE(filter.isSimilar(6000000, Pose2(0.25, 0.0, degToRad(1.5))));
  CHECK(filter.numPassed() == 4);
  CHECK(filter.numTotal() == 6);
}

}  // namespace cairn::mapping
