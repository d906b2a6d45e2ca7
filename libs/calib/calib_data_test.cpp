#include "calib/calib_data.h"

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::calib {
namespace {

TEST_CASE("ticks become wheel travel under the declared radii, and a wild jump is counted and skipped") {
  sensors::DiffDriveParameters declared;
  declared.wheel_radius_left_m = 0.1;
  declared.wheel_radius_right_m = 0.2;
  declared.ticks_per_revolution = 1000;
  TickAccumulator ticks(declared, 5000);
  std::vector<WheelSample> out;
  int bad = 0;
  ticks.add(1000, 50, 50, &out, &bad);
  ticks.add(2000, 1050, 550, &out, &bad);
  ticks.add(3000, 1'000'000, 550, &out, &bad);  // a counter glitch
  ticks.add(1500, 1060, 560, &out, &bad);       // out of order
  REQUIRE(out.size() == 2);
  CHECK(bad == 2);
  CHECK(out[1].left_m == Approx(2 * kPi * 0.1));
  CHECK(out[1].right_m == Approx(0.5 * 2 * kPi * 0.2));
}

TEST_CASE("odometry poses become the wheel travel of the arc that produced them") {
  OdometryAccumulator odometry(0.4);
  std::vector<WheelSample> out;
  int bad = 0;
  odometry.add(0, Pose2(), &out, &bad);
  odometry.add(100, Pose2::exp(Eigen::Vector3d(1.0, 0.0, 0.5)), &out, &bad);
  odometry.add(200, Pose2(NAN, 0.0, 0.0), &out, &bad);
  REQUIRE(out.size() == 2);
  CHECK(bad == 1);
  CHECK(out[1].left_m == Approx(1.0 - 0.5 * 0.5 * 0.4));
  CHECK(out[1].right_m == Approx(1.0 + 0.5 * 0.5 * 0.4));
}

TEST_CASE("the wheel track interpolates in time since its epoch and clamps at the ends") {
  const Utime epoch = 1'700'000'000'000'000;
  const WheelTrack track({{epoch, 0.0, 0.0}, {epoch + 1'000'000, 1.0, 2.0}}, epoch);
  CHECK(track.at(0.25).left_m == Approx(0.25));
  CHECK(track.at(0.25).right_m == Approx(0.5));
  CHECK(track.at(0.000001).left_m == Approx(0.000001).margin(1e-12));
  CHECK(track.at(5.0).right_m == 2.0);
  CHECK(track.at(-1.0).left_m == 0.0);
  CHECK(track.covers(0.0, 1.0));
  CHECK_FALSE(track.covers(0.0, 1.5));
}

}  // namespace
}  // namespace cairn::calib
