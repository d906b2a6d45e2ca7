#include "particle_slam/motion_model.h"

#include <cmath>

#include "testing/catch.h"

namespace cairn::particle_slam {

TEST_CASE("motion model samples have the odometry mean and the four-term spread") {
  MotionModelOptions options;
  MotionModel model(options);
  const Pose2 from(1.0, 2.0, 0.5);
  const Pose2 increment(0.8, 0.1, 0.3);
  const Eigen::Vector3d s = model.sigmas(increment);
  CHECK(s.x() == Approx(0.1 * 0.8 + 0.1 * 0.3 + 0.03 * 0.1));
  CHECK(s.y() == Approx(0.1 * 0.1 + 0.1 * 0.3 + 0.03 * 0.8));
  CHECK(s.z() == Approx(0.2 * 0.3 + 0.2 * std::hypot(0.8, 0.1)));
  std::mt19937_64 rng(3);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Pose2 d = from.between(model.sample(from, increment, 1.0, rng));
    const Eigen::Vector3d e(d.x() - 0.8, d.y() - 0.1, d.yaw() - 0.3);
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d std = (sum_sq / n - mean.cwiseProduct(mean)).cwiseSqrt();
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(mean[k]) < 4.0 * s[k] / std::sqrt(n));
    CHECK(std[k] == Approx(s[k]).epsilon(0.03));
  }
  CHECK(model.logDensity(from, increment, 1.0, from * increment) >
        model.logDensity(from, increment, 1.0, from * Pose2(0.9, 0.1, 0.3)));
}

TEST_CASE("the tracked model expects less motion than the odometry, more so when turning") {
  MotionModelOptions options;
  options.model = "tracked";
  options.slip_base = 0.02;
  options.slip_per_yaw_rate = 0.05;
  MotionModel model(options);
  const Pose2 straight = model.meanIncrement(Pose2(1.0, 0.0, 0.0), 1.0);
  CHECK(straight.x() == Approx(0.98));
  const Pose2 turning = model.meanIncrement(Pose2(0.0, 0.0, 1.0), 1.0);
  CHECK(turning.yaw() == Approx(1.0 - 0.02 - 0.05));
}

}  // namespace cairn::particle_slam
