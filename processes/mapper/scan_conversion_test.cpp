#include "scan_conversion.h"

#include <cmath>
#include <limits>

#include "testing/catch.h"

namespace cairn::mapper {

TEST_CASE("beams become returns, misses or nothing, in the base frame") {
  cairn::laser_scan_t scan{};
  scan.range_min_m = 0.1f;
  scan.range_max_m = 10.0f;
  scan.ranges_m = {2.0f, std::numeric_limits<float>::infinity(), 81.9f, std::nanf(""), 0.05f};
  scan.angles_rad = {0.0f, 1.5707964f, 0.0f, 0.0f, 0.0f};
  scan.num_beams = 5;
  ConversionCounts counts;
  // A lidar 0.1 m ahead of the base, facing backwards.
  const auto data = toRangeData(scan, Pose2(0.1, 0.0, 3.14159265358979), &counts);
  CHECK(counts.returns == 1);
  CHECK(counts.misses == 2);
  CHECK(counts.invalid == 2);
  REQUIRE(data.returns.size() == 1);
  CHECK(data.returns[0].x() == Approx(-1.9).margin(1e-5));
  CHECK(data.origin.x() == Approx(0.1).margin(1e-6));
  // A miss keeps its direction: the left beam of a backward lidar points right.
  CHECK(data.misses[0].y() < 0);
}

}  // namespace cairn::mapper
