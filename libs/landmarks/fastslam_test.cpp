#include "landmarks/fastslam.h"

#include "landmarks/landmark_test_world.h"
#include "testing/catch.h"

namespace cairn::landmarks {
namespace {

LandmarkSlamOptions options(const std::string& proposal, int particles) {
  LandmarkSlamOptions o;
  o.algorithm = "fastslam";
  o.motion.translation_per_translation = 0.05;
  o.motion.translation_per_rotation = 0.0;
  o.motion.rotation_per_translation = 0.05;
  o.motion.rotation_per_rotation = 0.0;
  o.fastslam.proposal = proposal;
  o.fastslam.particles = particles;
  return o;
}

}  // namespace

TEST_CASE("FastSLAM 2.0 keeps a circling robot within decimetres where odometry drifts by metres") {
  testing::TestWorldOptions world;
  world.steps = 1300;
  const auto steps = testing::simulate(world);
  FastSlam filter(options("observations", 20), Pose2());
  const auto r = testing::run(filter, steps);
  INFO("final " << r.final_error_m << " m, rmse " << r.rmse_m << ", odometry " << r.odometry_final_error_m
                << " m, landmarks " << r.landmarks << ", resamplings " << filter.resamplings());
  CHECK(r.odometry_final_error_m > 0.5);
  CHECK(r.odometry_final_error_m > 5 * r.final_error_m);
  CHECK(r.final_error_m < 0.15);
  CHECK(r.rmse_m < 0.15);
  CHECK(r.distinct_landmarks == 24);
  CHECK(r.landmarks <= 24 + 3);  // rare duplicates (see the EKF-SLAM test) in the reported particle
  CHECK(r.landmark_rmse_m < 0.15);
  CHECK(filter.resamplings() > 0);
}

TEST_CASE("FastSLAM 1.0 with the motion proposal also closes the loop, with more particles") {
  testing::TestWorldOptions world;
  world.steps = 700;
  const auto steps = testing::simulate(world);
  FastSlam filter(options("motion", 200), Pose2());
  const auto r = testing::run(filter, steps);
  INFO("final " << r.final_error_m << " m, rmse " << r.rmse_m << ", odometry " << r.odometry_final_error_m);
  CHECK(r.final_error_m < 0.3);
  // Associated at the drawn pose without its uncertainty, FastSLAM 1.0 duplicates more often.
  CHECK(r.distinct_landmarks == 24);
  CHECK(r.landmarks <= 24 + 8);
}

TEST_CASE("FastSLAM is deterministic for a seed") {
  testing::TestWorldOptions world;
  world.steps = 200;
  const auto steps = testing::simulate(world);
  FastSlam a(options("observations", 10), Pose2()), b(options("observations", 10), Pose2());
  testing::run(a, steps);
  testing::run(b, steps);
  CHECK(a.pose().isApprox(b.pose(), 0.0));
  CHECK(a.landmarks().size() == b.landmarks().size());
}

TEST_CASE("FastSLAM's odometry waits for the next scan but already moves the reported pose") {
  FastSlam filter(options("observations", 5), Pose2());
  filter.predict(Pose2(1.0, 0.0, 0.0), 0.1);
  filter.predict(Pose2(1.0, 0.0, kPi / 2), 0.1);
  CHECK(filter.pose().isApprox(Pose2(2.0, 0.0, kPi / 2), 1e-9));
  CHECK(filter.effectiveSampleSize() == Approx(5.0));
}

}  // namespace cairn::landmarks
