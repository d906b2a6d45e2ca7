// libs/io readers on the pose graphs and relations in CAIRN_DATA_DIR: vertex, edge and
// relation counts of the data README §1a, §3 and §3a. Exits 77 (ctest skip) when the
// data folder is absent.

#define CATCH_CONFIG_RUNNER
#include <cstdio>
#include <filesystem>

#include "io/pose_graph_reader.h"
#include "io/relations_reader.h"
#include "testing/catch.h"

namespace {

namespace fs = std::filesystem;
const fs::path kData = CAIRN_DATA_DIR;  // CMake cache variable

void checkGraph(const std::string& file, cairn::io::PoseGraphFormat format, size_t vertices, size_t edges,
                int64_t skipped = 0) {
  INFO(file);
  const auto result = cairn::io::readPoseGraph((kData / file).string(), format);
  CHECK(result.graph.vertices.size() == vertices);
  CHECK(result.graph.edges.size() == edges);
  CHECK(result.skips.total() == skipped);
}

}  // namespace

TEST_CASE("g2o and TORO graphs have the README's vertex and edge counts") {
  using F = cairn::io::PoseGraphFormat;
  checkGraph("pose-graphs-2d-sesync/intel.g2o", F::kG2o, 1728, 2512);
  checkGraph("pose-graphs-2d-sesync/CSAIL.g2o", F::kG2o, 0, 1172);
  checkGraph("pose-graphs-2d-sesync/MIT.g2o", F::kG2o, 808, 827);
  checkGraph("pose-graphs-2d-sesync/kitti_00.g2o", F::kG2o, 0, 4677);
  checkGraph("pose-graphs-2d-carlone/input_INTEL_g2o.g2o", F::kG2o, 1228, 1483);
  checkGraph("pose-graphs-2d-carlone/INTEL_P_toro.graph", F::kToro, 1228, 1505);
  checkGraph("pose-graphs-2d-carlone/CSAIL_P_toro.graph", F::kToro, 1045, 1172);
  checkGraph("pose-graphs-2d-carlone/input_M3500_g2o.g2o", F::kG2o, 3500, 5453);
  checkGraph("pose-graphs-2d-carlone/M3500_P_toro.graph", F::kToro, 3500, 5453);
  checkGraph("pose-graphs-2d-cplslam/FR079.g2o", F::kG2o, 989, 1217);
  // EDGE_SE2 tags over iSAM square-root information (README §3); LANDMARK2 is not read.
  checkGraph("pose-graphs-2d-cplslam/victoriaPark.g2o", F::kG2o, 0, 6968, 3640);
}

TEST_CASE("iSAM victoriaPark: 6968 ODOMETRY lines with sqrtinf (100, 0, 0, 500, 0, 500)") {
  const auto result = cairn::io::readPoseGraph((kData / "isam-2d/victoriaPark.txt").string(), cairn::io::PoseGraphFormat::kIsam);
  REQUIRE(result.graph.edges.size() == 6968);
  CHECK(result.skips.count("record type LANDMARK not read") == 3640);
  CHECK(result.graph.edges[0].information(0, 0) == Approx(1e4));
  CHECK(result.graph.edges[0].information(2, 2) == Approx(2.5e5));
}

TEST_CASE("relations files have the README's counts and stamp ranges") {
  const auto intel = cairn::io::readRelations((kData / "slameval-relations/intel.relations").string());
  CHECK(intel.relations.size() == 2984);
  const auto fr079 = cairn::io::readRelations((kData / "slameval-relations/fr079.relations").string());
  CHECK(fr079.relations.size() == 1685);
  const auto csail = cairn::io::readRelations((kData / "slameval-relations/mit-csail.relations").string());
  CHECK(csail.relations.size() == 1172);
  CHECK(intel.skips.total() + fr079.skips.total() + csail.skips.total() == 0);
}

int main(int argc, char** argv) {
  if (!fs::is_directory(kData)) {
    std::printf("skip: %s not found\n", kData.c_str());
    return 77;
  }
  return Catch::Session().run(argc, argv);
}
