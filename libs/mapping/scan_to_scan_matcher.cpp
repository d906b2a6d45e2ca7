#include "mapping/scan_to_scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Dense>
#include <nanoflann.hpp>

#include "core/angles.h"
#include "mapping/point_to_line.h"

namespace cairn::mapping {
namespace {

// nanoflann's view of a point cloud.
struct CloudAdaptor {
  const PointCloud& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(size_t index, size_t dim) const { return points[index][static_cast<Eigen::Index>(dim)]; }
  template <class Box> bool kdtree_get_bbox(Box& /*box*/) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 2>;

// The unit normal of the line through each point's two beam neighbours, or zero where a
// neighbour is missing or too far (an edge, a gap, the ends of the sweep).
std::vector<Eigen::Vector2d> lineNormals(const PointCloud& points, double max_gap_m) {
  std::vector<Eigen::Vector2d> normals(points.size(), Eigen::Vector2d::Zero());
  const float max_gap_sq = static_cast<float>(max_gap_m * max_gap_m);
  for (size_t i = 1; i + 1 < points.size(); ++i) {
    if ((points[i + 1] - points[i]).squaredNorm() > max_gap_sq || (points[i] - points[i - 1]).squaredNorm() > max_gap_sq) {
      continue;
    }
    const Eigen::Vector2d along = (points[i + 1] - points[i - 1]).cast<double>();
    if (along.norm() < 1e-6) continue;
    normals[i] = Eigen::Vector2d(-along.y(), along.x()).normalized();
  }
  return normals;
}

}  // namespace

std::optional<ScanToScanMatch> ScanToScanMatcher::match(const PointCloud& reference, const PointCloud& scan,
                                                        const Pose2& initial_T_reference_scan) const {
  if (reference.size() < 3 || scan.empty()) return std::nullopt;
  const std::vector<Eigen::Vector2d> normals = lineNormals(reference, options_.max_neighbour_gap_m);
  const CloudAdaptor cloud{reference};
  const KdTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));

  Eigen::Vector3d x = initial_T_reference_scan.vector();
  const Eigen::Vector2d t0 = initial_T_reference_scan.translation();
  ScanToScanMatch result;
  double max_distance = options_.max_correspondence_distance_m;
  for (;;) {
    const double max_distance_sq = max_distance * max_distance;
    bool converged = false;
    for (int it = 0; it < options_.iterations_per_stage && !converged; ++it) {
      const double c = std::cos(x[2]), s = std::sin(x[2]);
      PointToLineSystem system;
      for (const Eigen::Vector2f& q : scan) {
        const Eigen::Vector2d p(c * q.x() - s * q.y() + x[0], s * q.x() + c * q.y() + x[1]);
        const float query[2] = {static_cast<float>(p.x()), static_cast<float>(p.y())};
        uint32_t nearest = 0;
        float distance_sq = 0.f;
        if (tree.knnSearch(query, 1, &nearest, &distance_sq) != 1 || distance_sq > max_distance_sq) continue;
        const Eigen::Vector2d& n = normals[nearest];
        if (n.isZero()) continue;
        system.add(q.cast<double>(), c, s, n, n.dot(p - reference[nearest].cast<double>()), options_.huber_m);
      }
      result.matched = system.count;
      if (system.count < 3) return std::nullopt;
      // The mean cost, plus the pull toward the starting translation.
      Eigen::Matrix3d H = system.H / system.count;
      Eigen::Vector3d g = system.g / system.count;
      const double lambda = options_.translation_prior_weight;
      H(0, 0) += lambda;
      H(1, 1) += lambda;
      g.head<2>() += lambda * (x.head<2>() - t0);
      const Eigen::Vector3d step = -H.ldlt().solve(g);
      if (!step.allFinite()) return std::nullopt;
      x += step;
      converged = step.head<2>().norm() < 1e-6 && std::abs(step[2]) < 1e-6;
    }
    if (max_distance <= options_.min_correspondence_distance_m) break;
    max_distance = std::max(0.5 * max_distance, options_.min_correspondence_distance_m);
  }
  if (result.matched < options_.min_matched_fraction * static_cast<double>(scan.size())) return std::nullopt;
  result.T_reference_scan = Pose2(x[0], x[1], x[2]);
  const Pose2 correction = initial_T_reference_scan.between(result.T_reference_scan);
  if (correction.translation().norm() > options_.max_correction_m ||
      std::abs(correction.yaw()) > degToRad(options_.max_correction_deg)) {
    return std::nullopt;
  }
  return result;
}

}  // namespace cairn::mapping
