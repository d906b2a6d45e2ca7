#include "mapping/sparse_pose_adjustment.h"

#include <random>

#include "core/angles.h"
#include "testing/catch.h"

namespace cairn::mapping {
namespace {

// A square loop of 40 poses with biased, noisy odometry and one true loop closure.
struct SquareLoop {
  std::vector<Pose2> truth;
  std::vector<Pose2> odometry;
  std::vector<SpaConstraint> constraints;

  SquareLoop() {
    Pose2 pose;
    for (int k = 0; k < 40; ++k) {
      truth.push_back(pose);
      pose = pose * Pose2(1.0, 0.0, (k % 10 == 9) ? kPi / 2 : 0.0);
    }
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.005);
    odometry = {truth[0]};
    for (int k = 0; k + 1 < 40; ++k) {
      const Pose2 measured = truth[k].between(truth[k + 1]) * Pose2(2 * noise(rng), 2 * noise(rng), 0.01 + noise(rng));
      constraints.push_back({k, k + 1, measured, weightsToSqrtInformation(100.0, 300.0), false});
      odometry.push_back(odometry.back() * measured);
    }
    constraints.push_back({39, 0, truth[39].between(truth[0]), weightsToSqrtInformation(100.0, 300.0), true});
  }

  double maxError(const std::vector<Pose2>& poses) const {
    double error = 0.0;
    for (size_t k = 0; k < truth.size(); ++k) {
      error = std::max(error, (poses[k].translation() - truth[k].translation()).norm());
    }
    return error;
  }

  double solveWithOutlier(bool robust) const {
    std::vector<SpaConstraint> with_outlier = constraints;
    with_outlier.back().robust = false;  // the true closure is trusted here
    const Pose2 wrong = truth[20].between(truth[5]) * Pose2(1.0, 0.5, 0.2);
    with_outlier.push_back({20, 5, wrong, weightsToSqrtInformation(100.0, 300.0), robust});
    std::vector<Pose2> poses = odometry;
    SpaOptions options;
    options.huber_scale = 1.0;
    const SpaSummary summary = solveSpa(options, with_outlier, {0}, &poses);
    UNSCOPED_INFO(summary.oneLine());
    return maxError(poses);
  }
};

}  // namespace

TEST_CASE("SPA recovers a ground-truth loop from noisy odometry") {
  const SquareLoop loop;
  std::vector<Pose2> poses = loop.odometry;
  const SpaSummary summary = solveSpa(SpaOptions{}, loop.constraints, {0}, &poses);
  REQUIRE(summary.usable);
  CHECK(summary.final_cost < summary.initial_cost);
  CHECK(loop.maxError(loop.odometry) > 1.0);
  CAPTURE(loop.maxError(loop.odometry));
  CHECK(loop.maxError(poses) < 0.15);
  CHECK(poses[0].isApprox(loop.truth[0]));
  CHECK(summary.oneLine().find("iterations") != std::string::npos);
}

TEST_CASE("SPA's Huber loss limits the pull of a wrong loop closure") {
  const SquareLoop loop;
  const double robust_error = loop.solveWithOutlier(true);
  const double squared_error = loop.solveWithOutlier(false);
  CAPTURE(robust_error, squared_error);
  CHECK(robust_error < 0.5 * squared_error);
}

TEST_CASE("sqrt information squares back to the information") {
  Eigen::Matrix3d information;
  information << 50, 2, 1, 2, 40, 3, 1, 3, 200;
  const Eigen::Matrix3d S = sqrtInformation(information);
  CHECK((S.transpose() * S).isApprox(information));
  CHECK(S(1, 0) == 0.0);
}

}  // namespace cairn::mapping
