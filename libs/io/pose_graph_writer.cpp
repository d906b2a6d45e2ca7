#include "io/pose_graph_writer.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace cairn::io {

void writeG2o(const std::string& path, const PoseGraph& graph) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) throw std::runtime_error(path + ": cannot write");
  for (const auto& [id, pose] : graph.vertices) {
    std::fprintf(file.get(), "VERTEX_SE2 %lld %.17g %.17g %.17g\n", static_cast<long long>(id), pose.x(), pose.y(),
                 pose.yaw());
  }
  for (const auto& edge : graph.edges) {
    const auto& p = edge.T_from_to;
    const auto& m = edge.information;
    std::fprintf(file.get(), "EDGE_SE2 %lld %lld %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                 static_cast<long long>(edge.from), static_cast<long long>(edge.to), p.x(), p.y(), p.yaw(), m(0, 0),
                 m(0, 1), m(0, 2), m(1, 1), m(1, 2), m(2, 2));
  }
  if (std::ferror(file.get()) || std::fclose(file.release()) != 0) throw std::runtime_error(path + ": write failed");
}

}  // namespace cairn::io
