#include "landmarks/landmark_graph_optimizer.h"

#include <random>

#include "landmarks/landmark_test_world.h"
#include "testing/catch.h"

namespace cairn::landmarks {
namespace {

// The test world as an iSAM-style graph: noisy odometry edges and landmark edges (x, y in the
// pose frame), ids: poses 0..N, landmarks 10000 + j.
io::LandmarkGraph graphOf(const std::vector<testing::WorldStep>& steps, std::vector<Pose2>* truth) {
  io::LandmarkGraph graph;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 0.05);
  const auto landmarks = testing::testLandmarks();
  // The odometry noise the world draws (per 0.1 m step: x and yaw 0.05 * 0.1, y 0.3 of that).
  const double sigma = 0.05 * 0.1;
  const Eigen::Matrix3d information =
      Eigen::Vector3d(1 / (sigma * sigma), 1 / (0.09 * sigma * sigma), 1 / (sigma * sigma)).asDiagonal();
  truth->assign(1, Pose2());
  for (size_t k = 0; k < steps.size(); ++k) {
    graph.poses.edges.push_back({static_cast<int64_t>(k), static_cast<int64_t>(k + 1), steps[k].odometry_increment,
                                 information});
    truth->push_back(steps[k].truth);
    for (const auto& o : steps[k].scan.observations) {
      const Eigen::Vector2d p = steps[k].truth.inverse() * landmarks[static_cast<size_t>(o.id)];
      graph.landmark_edges.push_back({static_cast<int64_t>(k + 1), 10000 + o.id,
                                      p + Eigen::Vector2d(normal(rng), normal(rng)), Eigen::Matrix2d::Identity() * 400});
    }
  }
  return graph;
}

}  // namespace

TEST_CASE("optimising a landmark graph removes the odometry's drift") {
  testing::TestWorldOptions world;
  world.steps = 650;
  const auto steps = testing::simulate(world);
  std::vector<Pose2> truth;
  io::LandmarkGraph graph = graphOf(steps, &truth);
  const auto result = optimizeLandmarkGraph(LandmarkGraphOptions{}, &graph);
  INFO(result.summary.oneLine() << " " << result.error);
  REQUIRE(result.ok);
  CHECK(result.num_poses == 651);
  CHECK(result.num_landmarks == 24);
  CHECK(result.chi2_final < 0.2 * result.chi2_initial);
  // chi^2 per residual dimension near 1 at the optimum.
  const double dims = 3.0 * graph.poses.edges.size() + 2.0 * graph.landmark_edges.size();
  CHECK(result.chi2_final / dims == Approx(1.0).margin(0.3));
  double worst = 0.0;
  for (size_t k = 0; k < truth.size(); ++k) {
    worst = std::max(worst, (graph.poses.vertices.at(static_cast<int64_t>(k)).translation() - truth[k].translation()).norm());
  }
  CHECK(worst < 0.1);
  CHECK((graph.landmarks.at(10003) - testing::testLandmarks()[3]).norm() < 0.05);
}

TEST_CASE("a landmark graph whose ids clash or whose poses are not connected is refused with a reason") {
  io::LandmarkGraph clash;
  clash.poses.edges.push_back({0, 1, Pose2(1, 0, 0), Eigen::Matrix3d::Identity()});
  clash.landmark_edges.push_back({0, 1, Eigen::Vector2d(1, 0), Eigen::Matrix2d::Identity()});
  auto r = optimizeLandmarkGraph(LandmarkGraphOptions{}, &clash);
  CHECK_FALSE(r.ok);
  CHECK(r.error.find("both a pose and a landmark") != std::string::npos);
  io::LandmarkGraph orphan;
  orphan.poses.edges.push_back({0, 1, Pose2(1, 0, 0), Eigen::Matrix3d::Identity()});
  orphan.landmark_edges.push_back({5, 9, Eigen::Vector2d(1, 0), Eigen::Matrix2d::Identity()});
  r = optimizeLandmarkGraph(LandmarkGraphOptions{}, &orphan);
  CHECK_FALSE(r.ok);
  CHECK(r.error.find("pose 5") != std::string::npos);
}

}  // namespace cairn::landmarks
