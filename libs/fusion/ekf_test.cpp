#include "fusion/ekf.h"

#include <random>

#include <Eigen/LU>

#include "fusion/filter_factory.h"
#include "fusion/testing_models.h"
#include "fusion/ukf.h"
#include "testing/catch.h"

namespace cairn::fusion {
namespace {

// A constant-velocity target in 2D (x, y, vx, vy), position measured.
struct LinearSystem {
  double dt = 0.1;
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(4, 4);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(4, 4) * 0.01;
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 4);
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(2, 2) * 0.25;
  LinearSystem() {
    F(0, 2) = F(1, 3) = dt;
    R(0, 1) = R(1, 0) = 0.05;
  }
};

// The textbook Kalman filter, written out independently of the library.
struct TextbookKf {
  Eigen::VectorXd x;
  Eigen::MatrixXd P;
  void step(const LinearSystem& s, const Eigen::VectorXd& z) {
    x = s.F * x;
    P = s.F * P * s.F.transpose() + s.Q;
    const Eigen::MatrixXd K = P * s.H.transpose() * (s.H * P * s.H.transpose() + s.R).inverse();
    x = x + K * (z - s.H * x);
    P = (Eigen::MatrixXd::Identity(4, 4) - K * s.H) * P;
  }
};

void runAgainstKf(Filter& filter, double tolerance) {
  const LinearSystem s;
  const testing::LinearMeasurement h(s.H);
  TextbookKf kf{Eigen::VectorXd::Zero(4), Eigen::MatrixXd::Identity(4, 4)};
  filter.reset(kf.x, kf.P);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  Eigen::VectorXd truth(4);
  truth << 0.0, 0.0, 1.0, -0.5;
  for (int k = 0; k < 200; ++k) {
    truth = s.F * truth;
    const Eigen::Vector2d z(truth(0) + noise(rng), truth(1) + noise(rng));
    kf.step(s, z);
    REQUIRE(filter.predict(s.dt));
    REQUIRE(filter.update(h, z, s.R, 0.0, 0).accepted);
    REQUIRE((filter.state() - kf.x).cwiseAbs().maxCoeff() < tolerance);
    REQUIRE((filter.covariance() - kf.P).cwiseAbs().maxCoeff() < tolerance);
  }
}

}  // namespace

TEST_CASE("on a linear system the EKF is the Kalman filter") {
  const LinearSystem s;
  Ekf ekf(std::make_shared<testing::LinearProcess>(s.F, s.Q));
  runAgainstKf(ekf, 1e-12);
}

TEST_CASE("on a linear system the UKF is the Kalman filter too") {
  const LinearSystem s;
  Ukf ukf(std::make_shared<testing::LinearProcess>(s.F, s.Q), SigmaPointOptions{});
  runAgainstKf(ukf, 1e-9);
}

TEST_CASE("a measurement beyond the Mahalanobis gate leaves the estimate unchanged") {
  const LinearSystem s;
  Ekf ekf(std::make_shared<testing::LinearProcess>(s.F, s.Q));
  ekf.reset(Eigen::VectorXd::Zero(4), Eigen::MatrixXd::Identity(4, 4) * 0.01);
  const testing::LinearMeasurement h(s.H);
  const FilterUpdate outlier = ekf.update(h, Eigen::Vector2d(10.0, 0.0), s.R, 3.0, 0);
  CHECK_FALSE(outlier.accepted);
  CHECK(outlier.nis > 9.0);
  CHECK(ekf.state().isZero());
  CHECK(ekf.update(h, Eigen::Vector2d(0.1, 0.0), s.R, 3.0, 0).accepted);
}

TEST_CASE("fusion filter options built in code with a wrong-sized list get options::Error, not a read past it") {
  FilterOptions options;
  options.initial_state = {0.0, 0.0, 0.0};
  CHECK_THROWS_MATCHES(makeFilter(options), options::Error,
                       Catch::Matchers::Message("fusion filter options: initial_state: expected 8 elements, got 3"));
}

}  // namespace cairn::fusion
