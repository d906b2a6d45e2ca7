#include "fusion/fuser.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::fusion {
namespace {

FusionOptions testOptions(const std::string& type) {
  FusionOptions options;
  options.filter.type = type;
  options.odom.fuse = {false, false, false, true, true, true, false, false};
  options.odom.variances = {1, 1, 1, 0.01, 0.01, 0.01, 1, 1};
  options.imu.fuse = {false, false, false, false, false, true, false, false};
  options.imu.variances = {1, 1, 1, 1, 1, 1e-4, 1, 1};
  options.pose.fuse = {true, true, true, false, false, false, false, false};
  options.pose.variances = {0.01, 0.01, 0.01, 1, 1, 1, 1, 1};
  return options;
}

Observation odom(Utime utime, double vx, double yaw_rate) {
  Observation o;
  o.utime = utime;
  o.present.set(kObsVx).set(kObsVy).set(kObsYawRate);
  o.z(kObsVx) = vx;
  o.z(kObsYawRate) = yaw_rate;
  return o;
}

Observation gyro(Utime utime, double yaw_rate) {
  Observation o;
  o.utime = utime;
  o.present.set(kObsYawRate);
  o.z(kObsYawRate) = yaw_rate;
  return o;
}

constexpr Utime kStart = 1'000'000'000;
Utime at(double s) { return kStart + secondsToUtime(s); }

void driveCircle(Fuser& fuser, double seconds) {
  for (int k = 0; k <= static_cast<int>(seconds * 100); ++k) {
    if (k % 2 == 0) fuser.process(Input::kOdom, odom(at(k * 0.01), 1.0, 0.5));
    fuser.process(Input::kImu, gyro(at(k * 0.01), 0.5));
  }
}

bool finite(const Fuser& fuser, Utime utime) {
  const auto estimate = fuser.estimateAt(utime);
  return estimate && estimate->x.allFinite() && estimate->P.allFinite();
}

}  // namespace

TEST_CASE("each filter follows a circle driven with wheel odometry and a gyro") {
  for (const char* type : {"ekf", "ukf", "aukf"}) {
    Fuser fuser(testOptions(type));
    driveCircle(fuser, 2.0 * kPi / 0.5);  // one full turn of radius 2 m
    const auto estimate = fuser.estimateAt(at(4.0 * kPi));
    REQUIRE(estimate);
    INFO(type << ": " << estimate->x.transpose());
    CHECK(std::hypot(estimate->x(kX), estimate->x(kY)) < 0.1);
    CHECK(std::abs(wrapAngle(estimate->x(kYaw))) < 0.05);
    CHECK(fuser.stats(Input::kOdom).fused > 600);
    CHECK(fuser.stats(Input::kOdom).meanNisPerDof() < 3.0);
  }
}

TEST_CASE("a late input within the window is fused in order: the same result as in order") {
  for (const char* type : {"ekf", "ukf", "aukf"}) {
    Fuser in_order(testOptions(type)), late(testOptions(type));
    for (int k = 0; k < 50; ++k) {
      const Utime t = at(k * 0.01);
      in_order.process(Input::kOdom, odom(t, 1.0, 0.2));
      in_order.process(Input::kImu, gyro(t + 5000, 0.25));
      late.process(Input::kOdom, odom(t, 1.0, 0.2));
      if (k % 10 == 9) {  // the gyro arrives in bursts, 0.1 s behind
        for (int j = k - 9; j <= k; ++j) REQUIRE(late.process(Input::kImu, gyro(at(j * 0.01) + 5000, 0.25)) == Outcome::kFused);
      }
    }
    const auto a = in_order.estimateAt(at(0.5)), b = late.estimateAt(at(0.5));
    CHECK((a->x - b->x).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((a->P - b->P).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(late.stats(Input::kImu).fused_late == 45);
  }
}

TEST_CASE("an input older than its delay tolerance is dropped and counted") {
  Fuser fuser(testOptions("ekf"));
  fuser.process(Input::kOdom, odom(at(1.0), 1.0, 0.0));
  CHECK(fuser.process(Input::kImu, gyro(at(0.7), 0.0)) == Outcome::kDroppedLate);  // 0.3 s > 0.2 s
  CHECK(fuser.stats(Input::kImu).dropped_late == 1);
  CHECK(fuser.resets() == 0);
}

TEST_CASE("NaN and non-PSD inputs are rejected and the estimate stays finite") {
  Fuser fuser(testOptions("ukf"));
  fuser.process(Input::kOdom, odom(at(0.0), 1.0, 0.1));
  CHECK(fuser.process(Input::kOdom, odom(at(0.1), NAN, 0.1)) == Outcome::kRejectedInvalid);
  CHECK(fuser.process(Input::kImu, gyro(at(0.1), INFINITY)) == Outcome::kRejectedInvalid);
  Observation bad = odom(at(0.2), 1.0, 0.1);
  bad.covariance(kObsVx, kObsVx) = 0.01;
  bad.covariance(kObsYawRate, kObsYawRate) = 0.01;
  bad.covariance(kObsVx, kObsYawRate) = bad.covariance(kObsYawRate, kObsVx) = 1.0;
  CHECK(fuser.process(Input::kOdom, bad) == Outcome::kRejectedInvalid);
  CHECK(fuser.lastRejection() == "odom: the covariance is not positive semi-definite");
  CHECK(fuser.stats(Input::kOdom).rejected_invalid == 2);
  CHECK(fuser.stats(Input::kImu).rejected_invalid == 1);
  // Absurd but finite values may fail numerically; they never make the output NaN.
  fuser.process(Input::kOdom, odom(at(0.3), 1e300, -1e300));
  fuser.process(Input::kImu, gyro(at(0.31), 1e308));
  CHECK(finite(fuser, at(0.5)));
}

TEST_CASE("a gap of seconds resets the filter but keeps the pose, and says so") {
  Fuser fuser(testOptions("ekf"));
  for (int k = 0; k <= 100; ++k) fuser.process(Input::kOdom, odom(at(k * 0.01), 1.0, 0.0));
  const double x_before = fuser.estimateAt(at(1.0))->x(kX);
  fuser.process(Input::kOdom, odom(at(6.0), 0.0, 0.0));
  CHECK(fuser.resets() == 1);
  CHECK(fuser.lastReset().rfind("no input for 5", 0) == 0);
  const auto after = fuser.estimateAt(at(6.0));
  CHECK(after->x(kX) == Approx(x_before).margin(0.02));  // not extrapolated over the gap
  CHECK(after->x(kVx) == Approx(0.0).margin(1e-3));
  // The estimate is not extrapolated over a silence either.
  CHECK(fuser.estimateAt(at(60.0))->utime == at(6.0));
}

TEST_CASE("a clock jumping back far restarts the filter, a small step back is dropped") {
  Fuser fuser(testOptions("aukf"));
  for (int k = 0; k <= 100; ++k) fuser.process(Input::kOdom, odom(at(20.0 + k * 0.01), 1.0, 0.0));
  CHECK(fuser.process(Input::kOdom, odom(at(19.0), 1.0, 0.0)) == Outcome::kDroppedLate);
  CHECK(fuser.resets() == 0);
  CHECK(fuser.process(Input::kOdom, odom(at(1.0), 1.0, 0.0)) == Outcome::kFused);
  CHECK(fuser.resets() == 1);
  CHECK(fuser.lastReset().rfind("the clock jumped back", 0) == 0);
  CHECK(fuser.estimateAt(at(1.0))->x(kX) == Approx(0.0).margin(1e-9));
}

TEST_CASE("a pose correction pulls the estimate, an outlier beyond the gate does not") {
  FusionOptions options = testOptions("ekf");
  options.pose.mahalanobis_threshold = 5.0;
  Fuser fuser(options);
  for (int k = 0; k <= 100; ++k) fuser.process(Input::kOdom, odom(at(k * 0.01), 1.0, 0.0));
  Observation pose;
  pose.utime = at(1.0);
  pose.present.set(kObsX).set(kObsY).set(kObsYaw);
  pose.z << 1.05, 0.0, 0.0, 0, 0, 0, 0, 0;
  CHECK(fuser.process(Input::kPose, pose) == Outcome::kFused);
  pose.z(kObsX) = 50.0;
  CHECK(fuser.process(Input::kPose, pose) == Outcome::kRejectedGate);
  CHECK(fuser.stats(Input::kPose).rejected_gate == 1);
  CHECK(fuser.estimateAt(at(1.0))->x(kX) == Approx(1.0).margin(0.1));
}

}  // namespace cairn::fusion
