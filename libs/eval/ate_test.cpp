#include "eval/ate.h"

#include <cmath>

#include "testing/catch.h"

using namespace cairn;
using namespace cairn::eval;

TEST_CASE("ATE recovers the SE(2) offset of a rigidly moved trajectory and scores it zero") {
  io::Trajectory truth, estimate;
  const Pose2 T_est_gt(3.0, -2.0, 0.7);
  for (int i = 0; i < 30; ++i) {
    const Pose2 pose(0.1 * i * i, std::sin(0.4 * i), 0.2 * i);
    truth.push_back({i * 1000, pose});
    estimate.push_back({i * 1000, T_est_gt * pose});
  }
  const auto result = evaluateAte(estimate, truth, {});
  CHECK(result.used == 30);
  CHECK(result.rmse_m == Approx(0).margin(1e-9));
  CHECK(result.rmse_rot_deg == Approx(0).margin(1e-9));
  CHECK(result.T_gt_est.isApprox(T_est_gt.inverse(), 1e-9));
}

TEST_CASE("ATE of a noisy estimate is the RMSE of the residuals after alignment") {
  io::Trajectory truth = {{0, Pose2(0, 0, 0)}, {1, Pose2(1, 0, 0)}, {2, Pose2(1, 1, 0)}, {3, Pose2(0, 1, 0)}};
  io::Trajectory estimate = truth;
  // Opposite offsets keep the best alignment at the identity.
  estimate[0].pose = Pose2(-0.1, -0.1, 0);
  estimate[2].pose = Pose2(1.1, 1.1, 0);
  const auto result = evaluateAte(estimate, truth, {});
  CHECK(result.T_gt_est.isApprox(Pose2(), 1e-9));
  CHECK(result.rmse_m == Approx(std::sqrt(2 * 0.02 / 4)));
  CHECK(result.missing == 0);
}

TEST_CASE("error stats use the population standard deviation") {
  const auto stats = errorStats({1, 2, 3, 4});
  CHECK(stats.mean == 2.5);
  CHECK(stats.std == Approx(std::sqrt(1.25)));
  CHECK(stats.max == 4);
  CHECK(errorStats({}).count == 0);
}
