#include "io/landmark_graph_reader.h"

#include "io/landmark_graph_writer.h"
#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

TEST_CASE("iSAM LANDMARK lines are landmark edges with information R^T R") {
  const auto path = writeTempFile("vp.txt", std::string("ODOMETRY 0 1 1 0 0 100 0 0 500 0 500\n"
                                                         "LANDMARK 1 7000 11.5 -3.2 2 1 4\n"
                                                         "POINT2 3 4 5\n"));
  const auto result = readLandmarkGraph(path, LandmarkGraphFormat::kIsam);
  REQUIRE(result.graph.poses.edges.size() == 1);
  CHECK(result.graph.poses.edges[0].information(1, 1) == Approx(250000));
  REQUIRE(result.graph.landmark_edges.size() == 1);
  const LandmarkEdge& e = result.graph.landmark_edges[0];
  CHECK(e.pose == 1);
  CHECK(e.landmark == 7000);
  CHECK(e.p_pose_landmark.x() == Approx(11.5));
  // R = [2 1; 0 4]: R^T R = [4 2; 2 17].
  CHECK(e.information(0, 0) == Approx(4));
  CHECK(e.information(0, 1) == Approx(2));
  CHECK(e.information(1, 0) == Approx(2));
  CHECK(e.information(1, 1) == Approx(17));
  CHECK(result.skips.count("record type POINT2 not read") == 1);
}

TEST_CASE("g2o landmark tags read the information as written, or as square roots when told") {
  const std::string text = "VERTEX_SE2 0 0 0 0\nVERTEX_XY 5 1 2\nEDGE_SE2 0 1 1 0 0 100 0 0 500 0 500\n"
                           "EDGE_SE2_XY 0 5 1 2 3 1 5\nLANDMARK2 1 5 0 2 3 1 5\n";
  const auto path = writeTempFile("lm.g2o", text);
  const auto plain = readLandmarkGraph(path, LandmarkGraphFormat::kG2o);
  REQUIRE(plain.graph.landmark_edges.size() == 2);
  CHECK(plain.graph.landmarks.at(5).y() == 2);
  CHECK(plain.graph.landmark_edges[0].information(0, 1) == 1);
  CHECK(plain.graph.poses.edges.at(0).information(0, 0) == 100);
  const auto rooted = readLandmarkGraph(path, LandmarkGraphFormat::kG2o, true);
  CHECK(rooted.graph.landmark_edges[1].information(1, 1) == Approx(26));  // 1*1 + 5*5
  CHECK(rooted.graph.poses.edges.at(0).information(0, 0) == Approx(10000));
}

TEST_CASE("landmark lines that do not parse or whose information is not positive definite are bad lines") {
  const auto path = writeTempFile("bad.txt", std::string("LANDMARK 1 7000 11.5 nan 2 1 4\n"
                                                          "LANDMARK 1 7000 11.5\n"
                                                          "LANDMARK 1 7000 11.5 1 0 0 4\n"
                                                          "ODOMETRY 0 1 1 0 0 0 0 0 0 0 0\n"));
  const auto result = readLandmarkGraph(path, LandmarkGraphFormat::kIsam);
  CHECK(result.graph.landmark_edges.empty());
  CHECK(result.graph.poses.edges.empty());
  CHECK(result.skips.count("bad LANDMARK line") == 3);
  CHECK(result.skips.count("bad ODOMETRY line") == 1);
}

TEST_CASE("a landmark graph written as g2o reads back with the same numbers") {
  LandmarkGraph graph;
  graph.poses.vertices[0] = cairn::Pose2(0, 0, 0);
  graph.poses.vertices[1] = cairn::Pose2(1.0 / 3.0, 0.1, 0.2);
  graph.poses.edges.push_back({0, 1, cairn::Pose2(1.0 / 3.0, 0.1, 0.2), Eigen::Matrix3d::Identity() * 7});
  graph.landmarks[9] = Eigen::Vector2d(2.0 / 3.0, -1.0);
  Eigen::Matrix2d info;
  info << 3, 0.5, 0.5, 2;
  graph.landmark_edges.push_back({1, 9, Eigen::Vector2d(0.1, 0.7), info});
  const auto path = writeTempFile("out.g2o", std::string());
  writeLandmarkG2o(path, graph);
  const auto back = readLandmarkGraph(path, LandmarkGraphFormat::kG2o).graph;
  CHECK(back.poses.vertices.at(1).x() == graph.poses.vertices.at(1).x());
  CHECK(back.landmarks.at(9) == graph.landmarks.at(9));
  REQUIRE(back.landmark_edges.size() == 1);
  CHECK(back.landmark_edges[0].information == info);
  CHECK(back.landmark_edges[0].p_pose_landmark == graph.landmark_edges[0].p_pose_landmark);
  CHECK(landmarkGraphFormatFromPath("a/victoriaPark.txt") == LandmarkGraphFormat::kIsam);
  CHECK(landmarkGraphFormatFromPath("b.graph") == std::nullopt);
}
