#include <random>

#include "fusion/observation_model.h"
#include "fusion/planar_motion_model.h"
#include "testing/catch.h"
#include "testing/numerical_jacobian.h"

namespace cairn::fusion {
namespace {

StateVector randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  StateVector x;
  for (int i = 0; i < kStateSize; ++i) x(i) = u(rng);
  x(kYaw) = 0.7 * u(rng);  // away from the wrap, where the numerical derivative is defined
  return x;
}

}  // namespace

TEST_CASE("the motion model's Jacobian matches the numerical one") {
  const PlanarMotionModel model(StateVector::Constant(0.1));
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const StateVector x = randomState(rng);
    const double dt = 0.05 * (trial + 1);
    const auto f = [&](const StateVector& v) { return StateVector(model.predict(v, dt)); };
    const auto numerical = cairn::testing::numericalJacobian<kStateSize, kStateSize>(f, x);
    CHECK((model.jacobian(x, dt) - numerical).cwiseAbs().maxCoeff() < 1e-6);
  }
}

TEST_CASE("every observable's Jacobian matches the numerical one, with and without gyro bias") {
  ObservableMask all;
  all.set();
  std::mt19937 rng(13);
  for (bool gyro : {false, true}) {
    const ObservationModel model(all, gyro);
    for (int trial = 0; trial < 20; ++trial) {
      const StateVector x = randomState(rng);
      const auto h = [&](const StateVector& v) { return ObservableVector(model.predict(v)); };
      const auto numerical = cairn::testing::numericalJacobian<kObservableCount, kStateSize>(h, x);
      CHECK((model.jacobian(x) - numerical).cwiseAbs().maxCoeff() < 1e-6);
    }
  }
}

TEST_CASE("an input fusing some observables predicts only those, in order") {
  ObservableMask mask;
  mask.set(kObsYaw).set(kObsYawRate);
  const ObservationModel gyro(mask, true);
  StateVector x = StateVector::Zero();
  x(kYaw) = 0.3;
  x(kYawRate) = 0.5;
  x(kGyroBias) = 0.01;
  const Eigen::VectorXd z = gyro.predict(x);
  REQUIRE(z.size() == 2);
  CHECK(z(0) == 0.3);
  CHECK(z(1) == Approx(0.51));
  CHECK(gyro.angleIndices() == std::vector<int>{0});
}

}  // namespace cairn::fusion
