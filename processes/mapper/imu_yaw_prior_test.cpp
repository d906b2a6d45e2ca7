#include "imu_yaw_prior.h"

#include <cmath>
#include <limits>

#include "testing/catch.h"

namespace cairn::mapper {
namespace {

constexpr double kSpeed = 0.5, kYawRate = 0.3;  // an arc, 2 s long

// The truth at t: the arc from the origin.
Pose2 truthAt(double t) {
  const double yaw = kYawRate * t;
  return Pose2(kSpeed / kYawRate * std::sin(yaw), kSpeed / kYawRate * (1.0 - std::cos(yaw)), yaw);
}

// Odometry of the arc that reports only `yaw_fraction` of the turn (slip, a wrong track width).
Pose2 odometryAt(double t, double yaw_fraction) {
  const double w = yaw_fraction * kYawRate, yaw = w * t;
  return Pose2(kSpeed / w * std::sin(yaw), kSpeed / w * (1.0 - std::cos(yaw)), yaw);
}

ImuYawPriorOptions enabled() {
  ImuYawPriorOptions options;
  options.enabled = true;
  return options;
}

TEST_CASE("the gyro's rotation replaces the odometry's: a heading the wheels got wrong follows the truth") {
  ImuYawPriorOptions options = enabled();
  options.gyro_bias_radps = 0.01;  // the gyro reads rate * scale + bias; the options undo both
  options.gyro_scale = 1.02;
  ImuYawPrior prior(options);
  Pose2 out;
  for (int k = 0; k <= 400; ++k) {  // 200 Hz gyro, 50 Hz odometry, the gyro reading first
    const double t = k * 0.005;
    const Utime utime = secondsToUtime(t);
    REQUIRE(prior.addRate(utime, kYawRate * options.gyro_scale + options.gyro_bias_radps));
    if (k % 4 == 0) out = prior.apply(utime, odometryAt(t, 0.9));
  }
  const Pose2 truth = truthAt(2.0);
  CHECK(out.yaw() == Approx(truth.yaw()).margin(1e-9));
  CHECK((out.translation() - truth.translation()).norm() < 0.005);
  // The odometry alone is off by 10 % of the turn, and by centimetres at the end of the arc.
  CHECK(std::abs(odometryAt(2.0, 0.9).yaw() - truth.yaw()) > 0.05);
  CHECK((odometryAt(2.0, 0.9).translation() - truth.translation()).norm() > 0.02);
  CHECK(prior.stepsFromGyro() == 100);
  CHECK(prior.stepsFromOdometry() == 0);
}

TEST_CASE("a step the gyro does not cover keeps the odometry's rotation, and is counted") {
  ImuYawPrior prior(enabled());
  const Pose2 first = prior.apply(0, Pose2(1.0, 2.0, 0.5));
  CHECK(first.yaw() == Approx(0.5));  // the first pose is the odometry's: the prior's frame is the odometry's
  CHECK(first.x() == 1.0);
  // No reading at all over the step: the odometry's own step.
  const Pose2 second = prior.apply(100'000, Pose2(1.0, 2.0, 0.5) * Pose2(0.1, 0.0, 0.2));
  CHECK(second.yaw() == Approx(0.7));
  CHECK(second.x() == Approx(1.0 + 0.1 * std::cos(0.5)));
  // Readings that stop 0.1 s before the step ends (max_gap_s 0.05): not covered either.
  for (int k = 0; k <= 10; ++k) REQUIRE(prior.addRate(100'000 + k * 10'000, 1.0));
  const Pose2 third = prior.apply(300'000, second * Pose2(0.1, 0.0, 0.0));
  CHECK(third.yaw() == Approx(0.7));
  CHECK(prior.stepsFromOdometry() == 2);
  CHECK(prior.stepsFromGyro() == 0);
  // Covered: 0.3 s at 1 rad/s.
  for (int k = 1; k <= 30; ++k) REQUIRE(prior.addRate(300'000 + k * 10'000, 1.0));
  const Pose2 fourth = prior.apply(600'000, second * Pose2(0.1, 0.0, 0.0));
  CHECK(fourth.yaw() == Approx(0.7 + 0.3));
  CHECK(prior.stepsFromGyro() == 1);
}

TEST_CASE("a gyro reading that is not finite or not after the last one is dropped") {
  ImuYawPrior prior(enabled());
  CHECK(prior.addRate(1000, 0.1));
  CHECK_FALSE(prior.addRate(1000, 0.2));
  CHECK_FALSE(prior.addRate(900, 0.2));
  CHECK_FALSE(prior.addRate(2000, std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(prior.addRate(2000, std::numeric_limits<double>::infinity()));
  CHECK(prior.addRate(2000, 0.1));
}

}  // namespace
}  // namespace cairn::mapper
