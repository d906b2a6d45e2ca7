#include "sensors/wheel_odometry.h"

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::sensors {

TEST_CASE("one wheel revolution on both wheels drives one circumference") {
  DiffDriveParameters p;
  WheelOdometry odometry(p);
  odometry.update(0, 100, 200);
  odometry.update(1'000'000, 100 + 2000, 200 + 2000);
  CHECK(odometry.pose().x() == Approx(2 * kPi * 0.077));
  CHECK(odometry.pose().y() == Approx(0.0).margin(1e-12));
  CHECK(odometry.twist().vx_mps == Approx(2 * kPi * 0.077));
}

TEST_CASE("opposite wheel turns rotate in place") {
  DiffDriveParameters p;
  WheelOdometry odometry(p);
  odometry.update(0, 0, 0);
  // A full turn in place moves each wheel pi * track width.
  const double ticks = kPi * p.track_width_m / (2 * kPi * p.wheel_radius_left_m) * p.ticks_per_revolution;
  const auto t = static_cast<int64_t>(std::llround(ticks / 4));  // a quarter turn
  odometry.update(1'000'000, -t, t);
  CHECK(odometry.pose().yaw() == Approx(kPi / 2).margin(2e-3));
  CHECK(odometry.pose().translation().norm() < 1e-9);
}

TEST_CASE("a constant arc integrates exactly in one or many steps") {
  DiffDriveParameters p;
  WheelOdometry one(p), many(p);
  one.update(0, 0, 0);
  many.update(0, 0, 0);
  one.update(100, 30000, 36000);
  for (int i = 1; i <= 100; ++i) many.update(i, 300 * i, 360 * i);
  CHECK(one.pose().isApprox(many.pose(), 1e-9));
}

}  // namespace cairn::sensors
