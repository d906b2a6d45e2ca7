#include "fusion/models.h"

#include "core/angles.h"

namespace cairn::fusion {

void wrapAngles(Eigen::VectorXd& v, const std::vector<int>& angle_indices) {
  for (int i : angle_indices) v(i) = wrapAngle(v(i));
}

}  // namespace cairn::fusion
