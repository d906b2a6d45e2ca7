#include "eval/trajectory_lookup.h"

#include "testing/catch.h"

using namespace cairn;
using namespace cairn::eval;

namespace {
const io::Trajectory kTrajectory = {{1000, Pose2(0, 0, 0)}, {2000, Pose2(1, 0, 0)}, {4000, Pose2(3, 0, 0)}};
}

TEST_CASE("nearest lookup stays within the tolerance and prefers the earlier pose on a tie") {
  const LookupOptions nearest{Lookup::kNearest, 400};
  CHECK(poseAt(kTrajectory, 2000, nearest)->x() == 1);
  CHECK(poseAt(kTrajectory, 2300, nearest)->x() == 1);
  CHECK(poseAt(kTrajectory, 3700, nearest)->x() == 3);
  CHECK_FALSE(poseAt(kTrajectory, 3000, nearest));
  CHECK_FALSE(poseAt(kTrajectory, 500, nearest));
  CHECK(poseAt(kTrajectory, 1500, {Lookup::kNearest, 500})->x() == 0);  // tie between 1000 and 2000
  CHECK_FALSE(poseAt({}, 1000, nearest));
}

TEST_CASE("interpolation needs both neighbours within the tolerance") {
  const LookupOptions interpolate{Lookup::kInterpolate, 1000};
  CHECK(poseAt(kTrajectory, 1250, interpolate)->x() == Approx(0.25));
  CHECK(poseAt(kTrajectory, 4000, interpolate)->x() == 3);  // exact stamp, no neighbour needed
  CHECK(poseAt(kTrajectory, 3000, interpolate)->x() == Approx(2));  // both neighbours 1000 away
  CHECK_FALSE(poseAt(kTrajectory, 3000, LookupOptions{Lookup::kInterpolate, 999}));
  CHECK_FALSE(poseAt(kTrajectory, 4500, interpolate));
}

TEST_CASE("sampling at stamps counts the ones without a pose") {
  size_t missing = 0;
  const auto sampled = sampleAt(kTrajectory, {900, 2100, 9000}, {Lookup::kNearest, 200}, &missing);
  REQUIRE(sampled.size() == 2);
  CHECK(sampled[0].utime == 900);
  CHECK(sampled[1].pose.x() == 1);
  CHECK(missing == 1);
}
