#include "core/odometry_gate.h"

#include <cmath>
#include <limits>

#include "testing/catch.h"

namespace cairn {

TEST_CASE("odometry that jumps faster than a robot moves is rejected and is not the next base") {
  OdometryGate gate;
  Utime t = 1'000'000;
  CHECK(gate.check(t, Pose2(0, 0, 0)) == OdometryGate::Verdict::kOk);
  CHECK(gate.check(t + 15'000, Pose2(1e308, -1e308, 0)) == OdometryGate::Verdict::kJump);
  CHECK(gate.check(t + 25'000, Pose2(1e30, 0, 0)) == OdometryGate::Verdict::kJump);
  CHECK(gate.check(t + 30'000, Pose2(std::numeric_limits<double>::quiet_NaN(), 0, 0)) == OdometryGate::Verdict::kJump);
  CHECK(gate.check(t + 35'000, Pose2(50.0, 0, 0)) == OdometryGate::Verdict::kJump);  // 50 m in 35 ms
  CHECK(gate.check(t + 40'000, Pose2(0, 0, 3.0)) == OdometryGate::Verdict::kJump);   // a half turn in 40 ms
  // The next good pose continues from the last good one.
  CHECK(gate.check(t + 50'000, Pose2(0.05, 0, 0.01)) == OdometryGate::Verdict::kOk);
  CHECK(gate.check(t + 1'050'000, Pose2(1.0, 0.2, 0.5)) == OdometryGate::Verdict::kOk);
}

TEST_CASE("a real odometry reset is followed once three poses in a row agree") {
  OdometryGate gate;
  Utime t = 0;
  for (int i = 0; i < 10; ++i) CHECK(gate.check(t += 20'000, Pose2(100.0 + 0.01 * i, 5.0, 1.0)) == OdometryGate::Verdict::kOk);
  // The base rebooted: it counts from zero again.
  CHECK(gate.check(t += 20'000, Pose2(0.0, 0.0, 0.0)) == OdometryGate::Verdict::kJump);
  CHECK(gate.check(t += 20'000, Pose2(0.01, 0.0, 0.0)) == OdometryGate::Verdict::kJump);
  CHECK(gate.check(t += 20'000, Pose2(0.02, 0.0, 0.0)) == OdometryGate::Verdict::kAdopted);
  CHECK(gate.check(t += 20'000, Pose2(0.03, 0.0, 0.0)) == OdometryGate::Verdict::kOk);
  // Beyond 1000 km the frame is corrupt, however many agree.
  for (int i = 0; i < 5; ++i) CHECK(gate.check(t += 20'000, Pose2(2e6 + i, 0.0, 0.0)) == OdometryGate::Verdict::kJump);
}

}  // namespace cairn
