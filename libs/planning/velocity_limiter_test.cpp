#include "planning/velocity_limiter.h"

#include <cmath>

#include "testing/catch.h"

namespace cairn::planning {

TEST_CASE("the limiter clamps speed, yaw rate and their change per step") {
  VelocityLimits limits;  // 0.5 m/s, 1.5 rad/s, 0.8 m/s², 3 rad/s²
  VelocityLimiter limiter(limits);
  Twist cmd = limiter.limit({2.0, -5.0}, 0.1);
  CHECK(cmd.vx_mps == Approx(0.08));
  CHECK(cmd.yaw_rate_radps == Approx(-0.3));
  for (int i = 0; i < 50; ++i) cmd = limiter.limit({2.0, -5.0}, 0.1);
  CHECK(cmd.vx_mps == Approx(0.5));
  CHECK(cmd.yaw_rate_radps == Approx(-1.5));
  cmd = limiter.limit({std::nan(""), 0.0}, 0.1);
  CHECK(cmd.vx_mps == 0.0);
  CHECK(cmd.yaw_rate_radps == 0.0);
}

}  // namespace cairn::planning
