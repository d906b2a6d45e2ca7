#include "landmarks/pose_increment.h"

#include <cmath>

namespace cairn::landmarks {

IncrementJacobians composeIncrement(const Pose2& x, const Pose2& u) {
  const double c = std::cos(x.yaw()), s = std::sin(x.yaw());
  IncrementJacobians J;
  // Without wrapping in between, so that the result is smooth in theta + u_theta.
  J.pose = Pose2(x.x() + c * u.x() - s * u.y(), x.y() + s * u.x() + c * u.y(), x.yaw() + u.yaw());
  J.F << 1, 0, -s * u.x() - c * u.y(), 0, 1, c * u.x() - s * u.y(), 0, 0, 1;
  J.W << c, -s, 0, s, c, 0, 0, 0, 1;
  return J;
}

}  // namespace cairn::landmarks
