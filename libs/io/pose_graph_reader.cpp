#include "io/pose_graph_reader.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "io/plausibility.h"
#include "io/text_records.h"
#include "io/tokens.h"

namespace cairn::io {
namespace {

struct Tags {
  const char* vertex;  // nullptr: the format has no vertex lines
  std::vector<std::string_view> edges;
};

Tags tagsOf(PoseGraphFormat format) {
  switch (format) {
    case PoseGraphFormat::kG2o:
      return {"VERTEX_SE2", {"EDGE_SE2"}};
    case PoseGraphFormat::kToro:
      return {"VERTEX2", {"EDGE2"}};
    case PoseGraphFormat::kIsam:
      return {nullptr, {"ODOMETRY", "EDGE2"}};
  }
  return {};
}

// The six trailing numbers of an edge line as a full information matrix.
Eigen::Matrix3d information(PoseGraphFormat format, const std::vector<double>& v) {
  Eigen::Matrix3d m;
  switch (format) {
    case PoseGraphFormat::kG2o:
      m << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
      return m;
    case PoseGraphFormat::kToro:  // xx xy yy tt xt yt
      m << v[0], v[1], v[4], v[1], v[2], v[5], v[4], v[5], v[3];
      return m;
    case PoseGraphFormat::kIsam: {
      Eigen::Matrix3d r;
      r << v[0], v[1], v[2], 0, v[3], v[4], 0, 0, v[5];
      return r.transpose() * r;
    }
  }
  return m;
}

// What makes an edge unusable, or "": an information matrix that is not symmetric positive
// definite has no square root for the solver (a zero or negative weight, or noise); one
// beyond 1e18 (a nanometre's standard deviation: no sensor) overflows the solver's cost.
// The largest in the benchmark graphs of ../shared/data is 2.7e12 (Carlone's INTEL).
std::string badInformation(const Eigen::Matrix3d& information) {
  if (!information.allFinite()) return "information matrix is not finite";
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(information, Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success || !solver.eigenvalues().allFinite()) return "information matrix has no eigenvalues";
  const double smallest = solver.eigenvalues().minCoeff();
  if (!(smallest > 0.0)) {
    return "information matrix is not positive definite (smallest eigenvalue " + std::to_string(smallest) + ")";
  }
  if (solver.eigenvalues().maxCoeff() > 1e18) return "information matrix beyond any sensor's (eigenvalue above 1e18)";
  return "";
}

bool plausiblePose(const std::vector<double>& v) {
  return plausibleCoordinate(v[0]) && plausibleCoordinate(v[1]) && plausibleAngle(v[2]);
}

bool readIds(const std::vector<std::string_view>& tokens, size_t n, int64_t* ids) {
  for (size_t i = 0; i < n; ++i) {
    const auto id = parseInteger(tokens[1 + i]);
    if (!id) return false;
    ids[i] = *id;
  }
  return true;
}

}  // namespace

std::optional<PoseGraphFormat> poseGraphFormatFromPath(const std::string& path) {
  auto endsWith = [&path](const std::string& suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".g2o")) return PoseGraphFormat::kG2o;
  if (endsWith(".graph")) return PoseGraphFormat::kToro;
  return std::nullopt;
}

PoseGraphReadResult readPoseGraph(const std::string& path, PoseGraphFormat format) {
  PoseGraphReadResult result;
  const Tags tags = tagsOf(format);
  std::vector<double> values;
  forEachRecordLine(path, &result.skips, [&](const std::vector<std::string_view>& tokens, const std::string& where) {
    const bool is_vertex = tags.vertex && tokens[0] == tags.vertex;
    const bool is_edge = std::find(tags.edges.begin(), tags.edges.end(), tokens[0]) != tags.edges.end();
    if (!is_vertex && !is_edge) return result.skips.add("record type " + std::string(tokens[0]) + " not read", where);
    const size_t num_ids = is_vertex ? 1 : 2;
    const size_t num_values = is_vertex ? 3 : 9;
    int64_t ids[2] = {0, 0};
    const std::string bad = "bad " + std::string(tokens[0]) + " line";
    if (tokens.size() < 1 + num_ids + num_values || !readIds(tokens, num_ids, ids) ||
        !parseFiniteRange(tokens, 1 + num_ids, num_values, &values)) {
      return result.skips.add(bad, where, "too few fields, bad id or NaN");
    }
    if (!plausiblePose(values)) return result.skips.add(bad, where, "a coordinate beyond 1,000 km or an absurd angle");
    const Pose2 pose(values[0], values[1], values[2]);
    if (is_vertex) {
      result.graph.vertices[ids[0]] = pose;
      return;
    }
    const Eigen::Matrix3d info = information(format, std::vector<double>(values.begin() + 3, values.end()));
    if (const std::string problem = badInformation(info); !problem.empty()) return result.skips.add(bad, where, problem);
    result.graph.edges.push_back({ids[0], ids[1], pose, info});
  });
  return result;
}

}  // namespace cairn::io
