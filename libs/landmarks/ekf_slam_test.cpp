#include "landmarks/ekf_slam.h"

#include <Eigen/LU>

#include "landmarks/landmark_test_world.h"
#include "testing/catch.h"

namespace cairn::landmarks {
namespace {

LandmarkSlamOptions options() {
  LandmarkSlamOptions o;
  o.motion.translation_per_translation = 0.05;
  o.motion.translation_per_rotation = 0.0;
  o.motion.rotation_per_translation = 0.05;
  o.motion.rotation_per_rotation = 0.0;
  return o;
}

}  // namespace

TEST_CASE("EKF-SLAM keeps a circling robot within decimetres where odometry drifts by metres") {
  testing::TestWorldOptions world;
  world.steps = 1300;  // two laps
  const auto steps = testing::simulate(world);
  EkfSlam ekf(options(), Pose2());
  const auto r = testing::run(ekf, steps);
  INFO("final " << r.final_error_m << " m, odometry " << r.odometry_final_error_m << " m, landmarks " << r.landmarks);
  CHECK(r.odometry_final_error_m > 0.5);
  CHECK(r.odometry_final_error_m > 10 * r.final_error_m);
  CHECK(r.final_error_m < 0.1);
  CHECK(r.rmse_m < 0.1);
  CHECK(r.landmarks == 24);
  CHECK(r.landmark_rmse_m < 0.1);
  // The gate made the associations the ids would have. A true association falls beyond the
  // new-landmark distance (chi-square 99.9%) once in a thousand: those few duplicates are
  // pruned before they are confirmed.
  CHECK(r.summary.disagree == 0);
  CHECK(r.summary.duplicates < 0.002 * r.summary.observations);
  CHECK(r.summary.agree > 0.95 * r.summary.observations - 24);
}

TEST_CASE("EKF-SLAM's pose errors are consistent with its covariance") {
  testing::TestWorldOptions world;
  world.steps = 700;
  double nees = 0.0;
  int runs = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    world.seed = seed;
    const auto steps = testing::simulate(world);
    EkfSlam ekf(options(), Pose2());
    testing::run(ekf, steps);
    // Errors relative to the first pose, which is the map frame and known exactly.
    const Eigen::Vector3d e(ekf.pose().x() - steps.back().truth.x(), ekf.pose().y() - steps.back().truth.y(),
                            angleDiff(ekf.pose().yaw(), steps.back().truth.yaw()));
    nees += e.dot(ekf.poseCovariance().inverse() * e);
    ++runs;
  }
  // The mean of a 3-dof chi-square is 3; over 10 runs well inside [1, 9] unless over- or under-confident.
  CHECK(nees / runs > 0.5);
  CHECK(nees / runs < 9.0);
}

TEST_CASE("EKF-SLAM uses the sensor offset: ignoring a 0.5 m mount costs accuracy") {
  testing::TestWorldOptions world;
  world.steps = 700;
  world.T_base_sensor = Pose2(0.5, 0.2, 0.1);
  const auto steps = testing::simulate(world);
  EkfSlam with_mount(options(), Pose2());
  const auto right = testing::run(with_mount, steps);
  auto wrong_steps = steps;
  for (auto& s : wrong_steps) s.scan.T_base_sensor = Pose2();
  EkfSlam without(options(), Pose2());
  const auto wrong = testing::run(without, wrong_steps);
  INFO("with mount " << right.rmse_m << " m, without " << wrong.rmse_m << " m");
  CHECK(right.rmse_m < 0.1);
  CHECK(right.landmark_rmse_m < 0.1);
  CHECK(wrong.landmark_rmse_m > 3 * right.landmark_rmse_m);
}

TEST_CASE("EKF-SLAM prunes one-off clutter and keeps every real landmark") {
  testing::TestWorldOptions world;
  world.steps = 700;
  world.clutter_probability = 0.2;
  const auto steps = testing::simulate(world);
  EkfSlam ekf(options(), Pose2());
  const auto r = testing::run(ekf, steps);
  INFO("created " << r.summary.created << ", pruned " << r.summary.pruned << ", left " << r.landmarks);
  CHECK(r.summary.created > 24 + 50);
  CHECK(r.summary.pruned > 0);
  int clutter_left = 0, real = 0;
  for (const auto& l : ekf.landmarks()) (l.known_id < 0 ? clutter_left : real) += 1;
  CHECK(r.distinct_landmarks == 24);
  CHECK(real <= 24 + 2);  // at most a rare confirmed duplicate
  // Clutter seen once never reaches confirmation; what lies beyond the sensor's view stays.
  CHECK(clutter_left < 0.3 * (r.summary.created - 24));
  CHECK(r.final_error_m < 0.15);
}

TEST_CASE("EKF-SLAM associates by ids when told, with the same result as the gate on clean data") {
  testing::TestWorldOptions world;
  world.steps = 700;
  const auto steps = testing::simulate(world);
  auto o = options();
  EkfSlam gated(o, Pose2());
  const auto a = testing::run(gated, steps);
  o.association.use_known_ids = true;
  EkfSlam known(o, Pose2());
  const auto b = testing::run(known, steps);
  CHECK(a.landmarks == b.landmarks);
  CHECK(std::abs(a.final_error_m - b.final_error_m) < 0.02);
}

}  // namespace cairn::landmarks
