#include "fusion/adaptive_ukf.h"

#include <random>

#include "fusion/covariance.h"
#include "fusion/observation_model.h"
#include "fusion/planar_motion_model.h"
#include "testing/catch.h"

namespace cairn::fusion {
namespace {

AdaptiveUkf makeFilter(const StateVector& density, AdaptiveOptions adaptive) {
  AdaptiveUkf filter(std::make_shared<PlanarMotionModel>(density), SigmaPointOptions{}, adaptive);
  filter.reset(StateVector::Zero(), StateMatrix::Identity() * 0.01);
  return filter;
}

ObservationModel observes(int observable) {
  ObservableMask mask;
  mask.set(static_cast<size_t>(observable));
  return ObservationModel(mask, false);
}

}  // namespace

TEST_CASE("the adaptive UKF's measurement noise converges to the true noise level") {
  AdaptiveOptions adaptive;
  adaptive.forgetting_factor = 0.995;
  adaptive.adapt_process_noise = false;
  StateVector density = StateVector::Constant(1e-6);
  AdaptiveUkf filter = makeFilter(density, adaptive);
  const ObservationModel h = observes(kObsVx);
  // A robot at rest whose wheel speed is 3x noisier than declared (sigma 0.3 vs 0.1).
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  const Eigen::MatrixXd declared = Eigen::MatrixXd::Constant(1, 1, 0.01);
  for (int k = 0; k < 4000; ++k) {
    REQUIRE(filter.predict(0.02));
    REQUIRE(filter.update(h, Eigen::VectorXd::Constant(1, noise(rng)), declared, 0.0, 0).accepted);
  }
  const double estimated = filter.measurementNoiseEstimate(0)(0, 0);
  INFO("estimated variance " << estimated << ", true 0.09");
  CHECK(estimated == Approx(0.09).epsilon(0.15));
}

TEST_CASE("the adaptive UKF's process noise grows toward a random walk the model understates") {
  AdaptiveOptions adaptive;
  adaptive.forgetting_factor = 0.995;
  adaptive.adapt_measurement_noise = false;
  adaptive.max_ratio = 1e4;
  StateVector density = StateVector::Constant(1e-6);
  density(kVx) = 1e-3;  // the truth below walks with 0.1 m^2/s^3
  AdaptiveUkf filter = makeFilter(density, adaptive);
  const ObservationModel h = observes(kObsVx);
  std::mt19937 rng(5);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dt = 0.01, r = 0.01;
  double vx = 0.0;
  for (int k = 0; k < 20000; ++k) {
    vx += std::sqrt(0.1 * dt) * unit(rng);
    REQUIRE(filter.predict(dt));
    filter.update(h, Eigen::VectorXd::Constant(1, vx + std::sqrt(r) * unit(rng)), Eigen::MatrixXd::Constant(1, 1, r),
                  0.0, 0);
  }
  const double estimated = filter.processNoiseDensity()(kVx, kVx);
  INFO("estimated density " << estimated << ", true 0.1, declared 0.001");
  CHECK(estimated > 0.05);
  CHECK(estimated < 0.2);
}

TEST_CASE("adaptive noise estimates stay positive definite and bounded under wild innovations") {
  AdaptiveOptions adaptive;
  adaptive.min_ratio = 0.1;
  adaptive.max_ratio = 100.0;
  AdaptiveUkf filter = makeFilter(StateVector::Constant(1e-3), adaptive);
  ObservableMask mask;
  mask.set(kObsVx).set(kObsYawRate);
  const ObservationModel h(mask, false);
  const Eigen::Matrix2d R = Eigen::Vector2d(0.01, 0.001).asDiagonal();
  for (int k = 0; k < 500; ++k) {
    REQUIRE(filter.predict(0.01));
    // Alternating huge outliers and exact agreement drive the raw Sage-Husa estimate
    // both far above and below zero.
    const Eigen::Vector2d z = (k % 2 == 0) ? Eigen::Vector2d(1e3, -1e3) : Eigen::Vector2d(filter.state()(kVx), filter.state()(kYawRate));
    filter.update(h, z, R, 0.0, 0);
    const Eigen::MatrixXd R_hat = filter.measurementNoiseEstimate(0);
    REQUIRE(isPositiveSemiDefinite(R_hat));
    REQUIRE(R_hat.diagonal().minCoeff() >= 0.1 * 0.001 * (1 - 1e-9));
    REQUIRE(R_hat.diagonal().maxCoeff() <= 100.0 * 0.01 * (1 + 1e-9));
    REQUIRE(isPositiveSemiDefinite(filter.processNoiseDensity()));
    REQUIRE(filter.state().allFinite());
  }
}

}  // namespace cairn::fusion
