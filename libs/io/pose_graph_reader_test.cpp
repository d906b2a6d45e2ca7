#include "io/pose_graph_reader.h"

#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn::io;
using namespace cairn::io::testing;

TEST_CASE("g2o VERTEX_SE2 and EDGE_SE2 with upper-triangle information") {
  const auto path = writeTempFile("g.g2o", std::string("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0.1\n"
                                                        "EDGE_SE2 0 1 1 0 0.1 10 2 3 20 5 30\n\nFIX 0\n"));
  const auto result = readPoseGraph(path, PoseGraphFormat::kG2o);
  REQUIRE(result.graph.vertices.size() == 2);
  REQUIRE(result.graph.edges.size() == 1);
  const auto& info = result.graph.edges[0].information;
  CHECK(info(0, 1) == 2);
  CHECK(info(1, 0) == 2);
  CHECK(info(0, 2) == 3);
  CHECK(info(1, 1) == 20);
  CHECK(info(1, 2) == 5);
  CHECK(info(2, 2) == 30);
  CHECK(result.graph.edges[0].T_from_to.yaw() == Approx(0.1));
  CHECK(result.skips.count("record type FIX not read") == 1);
}

TEST_CASE("TORO EDGE2 orders information xx xy yy tt xt yt") {
  const auto path = writeTempFile("t.graph", std::string("VERTEX2 0 0 0 0\nEDGE2 0 1 1 0 0 10 2 20 30 3 5\n"));
  const auto info = readPoseGraph(path, PoseGraphFormat::kToro).graph.edges.at(0).information;
  CHECK(info(0, 0) == 10);
  CHECK(info(0, 1) == 2);
  CHECK(info(1, 1) == 20);
  CHECK(info(2, 2) == 30);
  CHECK(info(0, 2) == 3);
  CHECK(info(1, 2) == 5);
}

TEST_CASE("iSAM ODOMETRY carries square-root information R with information R^T R") {
  const auto path = writeTempFile("i.txt", std::string("ODOMETRY 0 1 1 0 0 100 0 0 500 0 500\n"
                                                        "LANDMARK 1 7000 1 2 1.58 0 1.58\n"
                                                        "ODOMETRY 1 2 1 0 nan 100 0 0 500 0 500\n"
                                                        "ODOMETRY 2 3 1 0\n"));
  const auto result = readPoseGraph(path, PoseGraphFormat::kIsam);
  REQUIRE(result.graph.edges.size() == 1);
  CHECK(result.graph.edges[0].information(0, 0) == Approx(10000));
  CHECK(result.graph.edges[0].information(2, 2) == Approx(250000));
  CHECK(result.skips.count("bad ODOMETRY line") == 2);
  CHECK(result.skips.count("record type LANDMARK not read") == 1);
  CHECK_THAT(result.skips.examples().at(1), Catch::Contains("i.txt: line 3"));
}

TEST_CASE("edges whose information is not positive definite and absurd poses are bad lines, with their line") {
  const auto path = writeTempFile("pd.g2o", std::string("VERTEX_SE2 0 0 0 0\n"
                                                         "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\n"
                                                         "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 0\n"      // zero yaw weight
                                                         "EDGE_SE2 0 1 1 0 0 1 2 0 1 0 1\n"      // indefinite
                                                         "EDGE_SE2 0 1 1 0 0 -1 0 0 -1 0 -1\n"   // negative
                                                         "EDGE_SE2 0 1 1 0 0 1e308 0 0 1e308 0 1e308\n"
                                                         "VERTEX_SE2 1 1e308 0 0\n"
                                                         "EDGE_SE2 0 1 1e300 0 0 1 0 0 1 0 1\n"));
  const auto result = readPoseGraph(path, PoseGraphFormat::kG2o);
  CHECK(result.graph.edges.size() == 1);
  CHECK(result.graph.vertices.size() == 1);
  CHECK(result.skips.count("bad EDGE_SE2 line") == 5);
  CHECK(result.skips.count("bad VERTEX_SE2 line") == 1);
  REQUIRE_FALSE(result.skips.examples().empty());
  CHECK_THAT(result.skips.examples().at(0), Catch::Contains("pd.g2o: line 3") && Catch::Contains("positive definite"));
}

TEST_CASE("pose graph format from the file name") {
  CHECK(poseGraphFormatFromPath("a/intel.g2o") == PoseGraphFormat::kG2o);
  CHECK(poseGraphFormatFromPath("INTEL_P_toro.graph") == PoseGraphFormat::kToro);
  CHECK_FALSE(poseGraphFormatFromPath("victoriaPark.txt"));
}
