#include "calib/observability.h"

#include <cmath>
#include <limits>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

// A 240-degree, 682-beam, 4 m scan from the origin facing +x, of walls y = +-1 (a corridor)
// and, optionally, an end wall x = 3.
LaserScan corridorScan(bool end_wall) {
  LaserScan scan;
  scan.range_min_m = 0.02f;
  scan.range_max_m = 4.0f;
  for (int i = 0; i < 682; ++i) {
    const double a = degToRad(-120.0 + 240.0 * i / 681.0);
    double r = std::numeric_limits<double>::infinity();
    if (std::abs(std::sin(a)) > 1e-9) r = std::min(r, 1.0 / std::abs(std::sin(a)));
    if (end_wall && std::cos(a) > 1e-9) r = std::min(r, 3.0 / std::cos(a));
    scan.angles_rad.push_back(static_cast<float>(a));
    scan.ranges_m.push_back(r <= 4.0 ? static_cast<float>(r) : std::numeric_limits<float>::infinity());
  }
  return scan;
}

}  // namespace

TEST_CASE("a corridor's parallel walls leave its direction unconstrained, an end wall constrains it") {
  const std::vector<double> weak = weakDirectionPoints({corridorScan(false), corridorScan(true)});
  REQUIRE(weak.size() == 2);
  CHECK(weak[0] < 1.0);
  CHECK(weak[1] > 20.0);
}

TEST_CASE("a window keeps its translation only where enough of its scans constrain it") {
  std::vector<Window> windows(2);
  windows[0].t0_s = 0.0, windows[0].t1_s = 1.0;
  windows[1].t0_s = 1.0, windows[1].t1_s = 2.0;
  const std::vector<double> times{0.0, 0.5, 1.0, 1.5, 2.0};
  markUnconstrainedTranslation(&windows, times, {100, 100, 100, 5, 5}, 20.0, 0.3);
  CHECK(windows[0].translation_constrained);
  CHECK_FALSE(windows[1].translation_constrained);
}

}  // namespace cairn::calib
