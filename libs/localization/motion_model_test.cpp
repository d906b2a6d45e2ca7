#include <cmath>
#include <random>

#include "core/angles.h"
#include "localization/motion_model.h"
#include "testing/catch.h"

namespace cairn::localization {
namespace {

MotionModelOptions noiseFree() {
  MotionModelOptions o;
  o.alpha1 = o.alpha2 = o.alpha3 = o.alpha4 = o.alpha5 = 0.0;
  return o;
}

TEST_CASE("without noise a particle moves exactly as the odometry did, in its own frame") {
  const MotionModel model(noiseFree());
  std::mt19937_64 rng(1);
  const Pose2 before(1.0, 2.0, 0.3), after(1.5, 2.4, 1.0);
  const Pose2 start(-4.0, 3.0, 2.0);
  for (const Pose2& a : {after, Pose2(0.6, 1.9, 0.3) /* backwards */, Pose2(1.0, 2.0, -2.0) /* turn on the spot */}) {
    const Pose2 moved = model.sample(start, before, a, rng);
    CHECK(moved.isApprox(start * before.between(a), 1e-9));
  }
}

TEST_CASE("noisy samples centre on the odometry motion, and tracked adds sideways slip") {
  MotionModelOptions o;
  const Pose2 before(0.0, 0.0, 0.0), after(0.2, 0.0, 0.0);
  std::mt19937_64 rng(2);
  const auto spread = [&](const MotionModelOptions& options, double* mean_x) {
    const MotionModel model(options);
    double sx = 0.0, sy = 0.0, syy = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const Pose2 p = model.sample(Pose2(), before, after, rng);
      sx += p.x();
      sy += p.y();
      syy += p.y() * p.y();
    }
    *mean_x = sx / n;
    return std::sqrt(syy / n - (sy / n) * (sy / n));
  };
  double mean_x = 0.0;
  const double lateral_diff = spread(o, &mean_x);
  CHECK(mean_x == Approx(0.2).margin(0.005));
  o.model = "tracked";
  o.alpha5 = 0.5;
  const double lateral_tracked = spread(o, &mean_x);
  CHECK(lateral_tracked > 1.2 * lateral_diff);
}

}  // namespace
}  // namespace cairn::localization
