#include "io/landmark_graph_reader.h"

#include <Eigen/Cholesky>

#include "io/text_records.h"
#include "io/tokens.h"

namespace cairn::io {
namespace {

enum class Record { kPoseVertex, kLandmarkVertex, kPoseEdge, kLandmarkEdge, kOther };

Record recordOf(std::string_view tag, LandmarkGraphFormat format) {
  if (format == LandmarkGraphFormat::kIsam) {
    if (tag == "ODOMETRY" || tag == "EDGE2") return Record::kPoseEdge;
    if (tag == "LANDMARK") return Record::kLandmarkEdge;
    return Record::kOther;
  }
  if (tag == "VERTEX_SE2") return Record::kPoseVertex;
  if (tag == "VERTEX_XY") return Record::kLandmarkVertex;
  if (tag == "EDGE_SE2") return Record::kPoseEdge;
  if (tag == "EDGE_SE2_XY" || tag == "LANDMARK2") return Record::kLandmarkEdge;
  return Record::kOther;
}

// The upper triangle, row by row, as a full symmetric matrix, or R^T R when it holds R.
template <int N>
Eigen::Matrix<double, N, N> fromUpperTriangle(const double* v, bool square_root) {
  Eigen::Matrix<double, N, N> m = Eigen::Matrix<double, N, N>::Zero();
  for (int r = 0, k = 0; r < N; ++r) {
    for (int c = r; c < N; ++c) m(r, c) = v[k++];
  }
  if (square_root) return m.transpose() * m;
  return m.template selfadjointView<Eigen::Upper>();
}

template <int N>
bool positiveDefinite(const Eigen::Matrix<double, N, N>& m) {
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(m);
  return llt.info() == Eigen::Success && m.allFinite();
}

}  // namespace

std::optional<LandmarkGraphFormat> landmarkGraphFormatFromPath(const std::string& path) {
  auto endsWith = [&path](const std::string& suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".txt")) return LandmarkGraphFormat::kIsam;
  if (endsWith(".g2o")) return LandmarkGraphFormat::kG2o;
  return std::nullopt;
}

LandmarkGraphReadResult readLandmarkGraph(const std::string& path, LandmarkGraphFormat format, bool sqrt_information) {
  LandmarkGraphReadResult result;
  const bool square_root = sqrt_information || format == LandmarkGraphFormat::kIsam;
  std::vector<double> v;
  forEachRecordLine(path, &result.skips, [&](const std::vector<std::string_view>& tokens, const std::string& where) {
    const Record record = recordOf(tokens[0], format);
    if (record == Record::kOther) return result.skips.add("record type " + std::string(tokens[0]) + " not read", where);
    const size_t num_ids = (record == Record::kPoseVertex || record == Record::kLandmarkVertex) ? 1 : 2;
    const size_t num_values = record == Record::kPoseVertex ? 3 : record == Record::kLandmarkVertex ? 2
                              : record == Record::kPoseEdge ? 9 : 5;
    const std::string bad = "bad " + std::string(tokens[0]) + " line";
    int64_t ids[2] = {0, 0};
    bool ok = tokens.size() >= 1 + num_ids + num_values && parseFiniteRange(tokens, 1 + num_ids, num_values, &v);
    for (size_t i = 0; ok && i < num_ids; ++i) {
      const auto id = parseInteger(tokens[1 + i]);
      ok = id.has_value();
      if (ok) ids[i] = *id;
    }
    if (!ok) return result.skips.add(bad, where, "too few fields, bad id or NaN");
    switch (record) {
      case Record::kPoseVertex:
        result.graph.poses.vertices[ids[0]] = Pose2(v[0], v[1], v[2]);
        return;
      case Record::kLandmarkVertex:
        result.graph.landmarks[ids[0]] = Eigen::Vector2d(v[0], v[1]);
        return;
      case Record::kPoseEdge: {
        const Eigen::Matrix3d information = fromUpperTriangle<3>(v.data() + 3, square_root);
        if (!positiveDefinite(information)) return result.skips.add(bad, where, "information not positive definite");
        result.graph.poses.edges.push_back({ids[0], ids[1], Pose2(v[0], v[1], v[2]), information});
        return;
      }
      case Record::kLandmarkEdge: {
        const Eigen::Matrix2d information = fromUpperTriangle<2>(v.data() + 2, square_root);
        if (!positiveDefinite(information)) return result.skips.add(bad, where, "information not positive definite");
        result.graph.landmark_edges.push_back({ids[0], ids[1], Eigen::Vector2d(v[0], v[1]), information});
        return;
      }
      case Record::kOther:
        return;
    }
  });
  return result;
}

}  // namespace cairn::io
