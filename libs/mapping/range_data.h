#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "core/pose2.h"

namespace cairn::mapping {

using PointCloud = std::vector<Eigen::Vector2f>;

// One scan in some frame: the sensor origin, the beam end points that hit something
// (`returns`) and points along beams that hit nothing (`misses`), which only clear space.
struct RangeData {
  Eigen::Vector2f origin = Eigen::Vector2f::Zero();
  PointCloud returns;
  PointCloud misses;
};

PointCloud transformPoints(const PointCloud& points_b, const Pose2& T_a_b);
RangeData transformRangeData(const RangeData& data_b, const Pose2& T_a_b);

// Keeps one point per occupied voxel of edge `size_m` (the first one seen), in input order.
PointCloud voxelFilter(const PointCloud& points, double size_m);

// Cartographer's adaptive voxel filter: the largest voxel size up to max_length_m that
// still leaves min_num_points, over the points within max_range_m of the origin.
struct AdaptiveVoxelFilterOptions {
  double max_length_m = 0.5;
  int min_num_points = 200;
  double max_range_m = 50.0;
  template <class V> void visit(V& v) {
    v("max_length_m", max_length_m, options::Range(0.001, 10.0));
    v("min_num_points", min_num_points, options::AtLeast(1));
    v("max_range_m", max_range_m, options::AtLeast(0.01));
  }
};
PointCloud adaptiveVoxelFilter(const PointCloud& points, const AdaptiveVoxelFilterOptions& options);

}  // namespace cairn::mapping
