#include "drivers/revolution_assembler.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::drivers {
namespace {

rplidar::Sample sample(int i, int per_revolution, Utime t0, Utime period_us) {
  rplidar::Sample s;
  const int k = i % per_revolution;
  s.angle_deg = 360.0 * k / per_revolution;
  s.distance_mm = k == 7 ? 0.0 : 2000.0;
  s.quality = 40;
  s.start = k == 0;
  s.utime = t0 + period_us * i / per_revolution;
  return s;
}

}  // namespace

TEST_CASE("one revolution becomes one scan stamped and timed per beam") {
  RevolutionOptions options;
  options.min_beams = 10;
  RevolutionAssembler assembler(options, 0.002);
  std::vector<LaserScan> scans;
  const Utime t0 = 1'000'000, period = 100'000;
  for (int i = 200; i < 400 * 3 + 1; ++i) {  // starts mid-revolution
    if (auto scan = assembler.add(sample(i, 400, t0, period))) scans.push_back(*scan);
  }
  // The partial first revolution is dropped; the second is complete when the third starts.
  REQUIRE(scans.size() == 2);
  const LaserScan& scan = scans.back();
  REQUIRE(scan.size() == 400);
  CHECK(scan.utime == t0 + 2 * period - 2000);
  CHECK(scan.scan_period_s == Approx(0.1));
  CHECK(scan.time_offset_s[200] == Approx(0.05));
  CHECK(std::isinf(scan.ranges_m[7]));
  CHECK(scan.ranges_m[8] == Approx(2.0));
  // Clockwise device angles become counter-clockwise REP-103 angles.
  CHECK(scan.angles_rad[100] == Approx(-kPi / 2));
  CHECK(scan.intensities[3] == 40.0f);
}

TEST_CASE("the range calibration takes the bias off the reading and divides by the scale") {
  RevolutionOptions options;
  options.min_beams = 10;
  options.range_scale = 1.02;
  options.range_bias_m = 0.03;
  RevolutionAssembler assembler(options, 0.0);
  std::vector<LaserScan> scans;
  for (int i = 0; i < 400 * 2; ++i) {
    if (auto scan = assembler.add(sample(i, 400, 1'000'000, 100'000))) scans.push_back(*scan);
  }
  REQUIRE(scans.size() == 1);
  CHECK(scans[0].ranges_m[8] == Approx((2.0 - 0.03) / 1.02));
  CHECK(std::isinf(scans[0].ranges_m[7]));  // no return stays no return
}

TEST_CASE("an upside-down mount with an offset maps device angles counter-clockwise") {
  RevolutionOptions options;
  options.upside_down = true;
  options.angle_offset_deg = 180.0;
  RevolutionAssembler assembler(options, 0.0);
  CHECK(assembler.toRadians(0.0) == Approx(-kPi));
  CHECK(assembler.toRadians(90.0) == Approx(-kPi / 2));
  CHECK(assembler.toRadians(270.0) == Approx(kPi / 2));
}

TEST_CASE("revolutions with too few samples are counted and not published") {
  RevolutionOptions options;
  options.min_beams = 100;
  RevolutionAssembler assembler(options, 0.0);
  int published = 0;
  for (int i = 0; i < 50 * 4; ++i) published += assembler.add(sample(i, 50, 0, 100'000)) ? 1 : 0;
  CHECK(published == 0);
  CHECK(assembler.shortRevolutions() == 3);
}

}  // namespace cairn::drivers
