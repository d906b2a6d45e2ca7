#include "io/landmark_graph_writer.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "io/pose_graph_writer.h"

namespace cairn::io {

void writeLandmarkG2o(const std::string& path, const LandmarkGraph& graph) {
  writeG2o(path, graph.poses);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "a"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot write");
  for (const auto& [id, p] : graph.landmarks) {
    std::fprintf(file.get(), "VERTEX_XY %lld %.17g %.17g\n", static_cast<long long>(id), p.x(), p.y());
  }
  for (const auto& edge : graph.landmark_edges) {
    const auto& p = edge.p_pose_landmark;
    const auto& m = edge.information;
    std::fprintf(file.get(), "EDGE_SE2_XY %lld %lld %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(edge.pose),
                 static_cast<long long>(edge.landmark), p.x(), p.y(), m(0, 0), m(0, 1), m(1, 1));
  }
  if (std::ferror(file.get()) || std::fclose(file.release()) != 0) throw std::runtime_error(path + ": write failed");
}

}  // namespace cairn::io
