#include <cmath>

#include "odometry_buffer.h"
#include "testing/catch.h"

namespace cairn::localizer {
namespace {

TEST_CASE("odometry is interpolated at the scan stamp and refused beyond the gap") {
  OdometryBuffer buffer(0.5);
  CHECK_FALSE(buffer.at(0));
  CHECK(buffer.add(1'000'000, Pose2(0.0, 0.0, 0.0)));
  CHECK(buffer.add(1'100'000, Pose2(1.0, 0.0, 0.2)));
  CHECK(buffer.at(1'050'000)->isApprox(Pose2::interpolate(Pose2(), Pose2(1.0, 0.0, 0.2), 0.5)));
  CHECK(buffer.at(1'400'000)->isApprox(Pose2(1.0, 0.0, 0.2)));  // newest, within the gap
  CHECK_FALSE(buffer.at(1'700'000));
  CHECK_FALSE(buffer.add(1'050'000, Pose2()));  // out of order
  CHECK_FALSE(buffer.add(1'200'000, Pose2(std::nan(""), 0.0, 0.0)));
}

}  // namespace
}  // namespace cairn::localizer
