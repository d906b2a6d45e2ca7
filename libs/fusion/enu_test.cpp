#include "fusion/enu.h"

#include "testing/catch.h"

namespace cairn::fusion {

TEST_CASE("geodetic points map to east-north-up metres at the datum") {
  const Geodetic datum{48.8566, 2.3522, 35.0};
  const EnuFrame frame(datum);
  CHECK(frame.toEnu(datum).norm() < 1e-6);
  // 0.001 deg of latitude is ~111.2 m north; of longitude ~73.3 m east at 48.86 deg.
  const Eigen::Vector3d north = frame.toEnu({48.8576, 2.3522, 35.0});
  CHECK(north.x() == Approx(0.0).margin(1e-6));
  CHECK(north.y() == Approx(111.2).epsilon(0.002));
  const Eigen::Vector3d east = frame.toEnu({48.8566, 2.3532, 35.0});
  CHECK(east.x() == Approx(73.3).epsilon(0.003));
  CHECK(east.z() == Approx(0.0).margin(0.01));
  CHECK(frame.toEnu({48.8566, 2.3522, 45.0}).z() == Approx(10.0).epsilon(1e-6));
}

}  // namespace cairn::fusion
