#include "io/pose_graph_writer.h"

#include <stdexcept>

#include "io/pose_graph_reader.h"
#include "io/test_support.h"
#include "testing/catch.h"

using namespace cairn;
using namespace cairn::io;
using namespace cairn::io::testing;

TEST_CASE("writeG2o then readPoseGraph gives back the same graph, bit for bit") {
  PoseGraph graph;
  graph.vertices[0] = Pose2(0, 0, 0);
  graph.vertices[7] = Pose2(1.0 / 3.0, -2e-17, 3.0);
  graph.vertices[3] = Pose2(-1e6, 0.1, -0.7);
  Eigen::Matrix3d info;
  info << 10, 0.5, -0.25, 0.5, 20, 1e-9, -0.25, 1e-9, 1000.0 / 3.0;
  graph.edges.push_back({0, 3, Pose2(0.1, 0.2, 0.3), info});
  graph.edges.push_back({7, 0, Pose2(-5, 1.0 / 7.0, -3.1), Eigen::Matrix3d::Identity()});
  const std::string path = writeTempFile("written.g2o", std::string());
  writeG2o(path, graph);

  const auto back = readPoseGraph(path, PoseGraphFormat::kG2o);
  CHECK(back.skips.total() == 0);
  REQUIRE(back.graph.vertices.size() == graph.vertices.size());
  for (const auto& [id, pose] : graph.vertices) {
    REQUIRE(back.graph.vertices.count(id) == 1);
    CHECK(back.graph.vertices.at(id).vector() == pose.vector());
  }
  REQUIRE(back.graph.edges.size() == 2);
  for (size_t k = 0; k < 2; ++k) {
    CHECK(back.graph.edges[k].from == graph.edges[k].from);
    CHECK(back.graph.edges[k].to == graph.edges[k].to);
    CHECK(back.graph.edges[k].T_from_to.vector() == graph.edges[k].T_from_to.vector());
    CHECK(back.graph.edges[k].information == graph.edges[k].information);
  }
}

TEST_CASE("writeG2o names the file it cannot write") {
  const std::string path = "/nonexistent-dir-for-cairn-test/out.g2o";
  CHECK_THROWS_WITH(writeG2o(path, PoseGraph{}), Catch::Contains(path));
}
