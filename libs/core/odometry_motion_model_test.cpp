#include "core/odometry_motion_model.h"

#include <cmath>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn {
namespace {

OdometryMotionModelOptions noiseFree() {
  OdometryMotionModelOptions o;
  o.translation_per_translation = o.translation_per_rotation = 0.0;
  o.rotation_per_translation = o.rotation_per_rotation = 0.0;
  return o;
}

}  // namespace

TEST_CASE("odometry motion model samples have the odometry mean and the four-term spread") {
  const OdometryMotionModel model{OdometryMotionModelOptions{}};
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

TEST_CASE("without noise a sample moves as the odometry did, backwards and on the spot too") {
  // Only the floors of 1 mm and 1 mrad (which keep the density finite at a standstill) are
  // left, so every sample lies within 5 of them of where the odometry went.
  const OdometryMotionModel model(noiseFree());
  std::mt19937_64 rng(1);
  const Pose2 start(-4.0, 3.0, 2.0);
  for (const Pose2& increment : {Pose2(0.5, 0.1, 0.7), Pose2(-0.4, 0.05, 0.2) /* backwards */,
                                 Pose2(0.0, 0.0, -2.0) /* turn on the spot */}) {
    for (int i = 0; i < 100; ++i) {
      const Pose2 d = (start * increment).between(model.sample(start, increment, 0.1, rng));
      CHECK(std::hypot(d.x(), d.y()) < 5e-3 * std::sqrt(2.0));
      CHECK(std::abs(wrapAngle(d.yaw())) < 5e-3);
    }
  }
}

TEST_CASE("the density is normalised and its spread grows with the motion") {
  const OdometryMotionModel model{OdometryMotionModelOptions{}};
  const Pose2 increment(0.3, 0.0, 0.1);
  // Riemann sum of the density over +-6 sigma in every axis.
  const Eigen::Vector3d s = model.sigmas(increment);
  const int steps = 40;
  double total = 0.0;
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < steps; ++j) {
      for (int k = 0; k < steps; ++k) {
        const Eigen::Vector3d u = (Eigen::Vector3d(i, j, k) + Eigen::Vector3d::Constant(0.5)) / steps * 12.0 -
                                  Eigen::Vector3d::Constant(6.0);
        const Pose2 to(increment.x() + u.x() * s.x(), increment.y() + u.y() * s.y(), increment.yaw() + u.z() * s.z());
        total += std::exp(model.logDensity(Pose2(), increment, 0.1, to));
      }
    }
  }
  const double cell = (12.0 / steps) * (12.0 / steps) * (12.0 / steps) * s.x() * s.y() * s.z();
  CHECK(total * cell == Approx(1.0).epsilon(0.01));
  const Eigen::Vector3d longer = model.sigmas(Pose2(0.6, 0.0, 0.1));
  CHECK(longer.x() > s.x());
  CHECK(longer.z() > s.z());
  // Standing still keeps a finite density.
  CHECK(std::isfinite(model.logDensity(Pose2(), Pose2(), 0.1, Pose2())));
}

TEST_CASE("the tracked model expects less motion than the odometry, more so when turning") {
  OdometryMotionModelOptions options;
  options.model = "tracked";
  options.slip_base = 0.02;
  options.slip_per_yaw_rate = 0.05;
  const OdometryMotionModel model(options);
  const Pose2 straight = model.meanIncrement(Pose2(1.0, 0.0, 0.0), 1.0);
  CHECK(straight.x() == Approx(0.98));
  const Pose2 turning = model.meanIncrement(Pose2(0.0, 0.0, 1.0), 1.0);
  CHECK(turning.yaw() == Approx(1.0 - 0.02 - 0.05));
  // The differential model takes the odometry as it is.
  CHECK(OdometryMotionModel(OdometryMotionModelOptions{}).meanIncrement(Pose2(0.0, 0.0, 1.0), 1.0).yaw() == Approx(1.0));
}

TEST_CASE("the reversed increment backs up by what the odometry reported forward, turning the same way") {
  const Pose2 measured(0.5, 0.1, 0.3);
  const Pose2 reversed = OdometryMotionModel::reversed(measured);
  CHECK(reversed.isApprox(Pose2(-0.5, -0.1, 0.3)));
  CHECK(OdometryMotionModel::reversed(reversed).isApprox(measured));
  // A turn on the spot has no translation to reverse.
  CHECK(OdometryMotionModel::reversed(Pose2(0.0, 0.0, 1.0)).isApprox(Pose2(0.0, 0.0, 1.0)));
}

TEST_CASE("a scan's pose counts as off the increment beyond 3 sigma of the translation noise, at least a cell") {
  const OdometryMotionModel model{OdometryMotionModelOptions{}};
  const Pose2 step(1.0, 0.0, 0.0);
  const Eigen::Vector3d s = model.sigmas(step);
  CHECK(model.clearlyOffM(step, 0.05) == Approx(3.0 * std::hypot(s.x(), s.y())));
  // A slow step: the cell is the floor.
  CHECK(model.clearlyOffM(Pose2(0.01, 0.0, 0.0), 0.05) == Approx(0.05));
  // A 1 m step is off by 2 m if it was reversed: far beyond the noise.
  CHECK(2.0 * step.x() > model.clearlyOffM(step, 0.05));
}

}  // namespace cairn
