#include "core/angles.h"

#include "testing/catch.h"

namespace cairn {

TEST_CASE("wrapAngle maps every angle into the half-open interval from -pi to pi") {
  CHECK(wrapAngle(0.0) == Approx(0.0));
  CHECK(wrapAngle(kPi) == Approx(-kPi));
  CHECK(wrapAngle(-kPi) == Approx(-kPi));
  CHECK(wrapAngle(3 * kPi + 0.1) == Approx(-kPi + 0.1));
  CHECK(wrapAngle(-7.0) == Approx(-7.0 + 2 * kPi));
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrapAngle(a);
    CHECK(w >= -kPi);
    CHECK(w < kPi);
    CHECK(std::cos(w) == Approx(std::cos(a)).margin(1e-12));
    CHECK(std::sin(w) == Approx(std::sin(a)).margin(1e-12));
  }
}

TEST_CASE("angleDiff takes the short way round") {
  CHECK(angleDiff(degToRad(179), degToRad(-179)) == Approx(degToRad(-2)));
  CHECK(angleDiff(degToRad(-179), degToRad(179)) == Approx(degToRad(2)));
  CHECK(radToDeg(degToRad(42.0)) == Approx(42.0));
}

}  // namespace cairn
