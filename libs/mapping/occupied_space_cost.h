#pragma once

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include "mapping/probability_grid.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

// Presents a probability grid to ceres::BiCubicInterpolator as a grid of free-space costs,
// sampled at cell centres; outside cells cost the maximum, as Cartographer pads them.
class FreeSpaceCostGrid {
 public:
  enum { DATA_DIMENSION = 1 };
  explicit FreeSpaceCostGrid(const ProbabilityGrid& grid) : grid_(grid) {}
  void GetValue(int row, int column, double* value) const {
    *value = 1.0 - grid_.probability(Eigen::Array2i(column, row));
  }

 private:
  const ProbabilityGrid& grid_;
};

// Residual per point: the interpolated cost where the pose puts it. Pose is (x, y, yaw).
class OccupiedSpaceCost {
 public:
  OccupiedSpaceCost(double scaling, const PointCloud& points, const ProbabilityGrid& grid)
      : scaling_(scaling), points_(points), grid_(grid), adapter_(grid), interpolator_(adapter_) {}

  template <class T> bool operator()(const T* const pose, T* residual) const {
    using std::cos;
    using std::sin;
    const T c = cos(pose[2]);
    const T s = sin(pose[2]);
    const double inverse_resolution = 1.0 / grid_.resolution();
    const double origin_x = grid_.origin().x();
    const double origin_y = grid_.origin().y();
    for (size_t i = 0; i < points_.size(); ++i) {
      const T x = c * T(points_[i].x()) - s * T(points_[i].y()) + pose[0];
      const T y = s * T(points_[i].x()) + c * T(points_[i].y()) + pose[1];
      const T column = (x - origin_x) * inverse_resolution - 0.5;
      const T row = (y - origin_y) * inverse_resolution - 0.5;
      // A pose so far off (or not finite) that the cell index overflows an int: no valid step.
      if (!(std::abs(scalar(column)) < kMaxCells && std::abs(scalar(row)) < kMaxCells)) return false;
      interpolator_.Evaluate(row, column, &residual[i]);
      residual[i] = scaling_ * residual[i];
    }
    return true;
  }

  static constexpr double kMaxCells = 1e8;
  static double scalar(double v) { return v; }
  template <class J> static double scalar(const J& jet) { return jet.a; }

  static ceres::CostFunction* create(double weight, const PointCloud& points, const ProbabilityGrid& grid) {
    const double scaling = weight / std::sqrt(static_cast<double>(points.size()));
    return new ceres::AutoDiffCostFunction<OccupiedSpaceCost, ceres::DYNAMIC, 3>(
        new OccupiedSpaceCost(scaling, points, grid), static_cast<int>(points.size()));
  }

 private:
  double scaling_;
  const PointCloud& points_;
  const ProbabilityGrid& grid_;
  FreeSpaceCostGrid adapter_;
  ceres::BiCubicInterpolator<FreeSpaceCostGrid> interpolator_;
};

}  // namespace cairn::mapping
