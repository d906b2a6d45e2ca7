#include "localization/beam_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.h"

namespace cairn::localization {

double castRay(const LocalizationMap& map, const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
               double max_range_m) {
  const double res = map.resolution_m;
  const double gx = (origin.x() - map.origin_x_m) / res;
  const double gy = (origin.y() - map.origin_y_m) / res;
  int ix = static_cast<int>(std::floor(gx));
  int iy = static_cast<int>(std::floor(gy));
  const int step_x = direction.x() >= 0 ? 1 : -1;
  const int step_y = direction.y() >= 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  // Ray parameter (in cells) to the next vertical / horizontal cell boundary, and per cell.
  const double dx = std::abs(direction.x()) > 1e-12 ? 1.0 / std::abs(direction.x()) : inf;
  const double dy = std::abs(direction.y()) > 1e-12 ? 1.0 / std::abs(direction.y()) : inf;
  double t_x = dx == inf ? inf : (step_x > 0 ? (ix + 1 - gx) : (gx - ix)) * dx;
  double t_y = dy == inf ? inf : (step_y > 0 ? (iy + 1 - gy) : (gy - iy)) * dy;
  const double t_max = max_range_m / res;
  double t = 0.0;
  while (t <= t_max) {
    if (map.occupied(ix, iy)) return std::min(t * res, max_range_m);
    if (t_x < t_y) {
      t = t_x;
      t_x += dx;
      ix += step_x;
    } else {
      t = t_y;
      t_y += dy;
      iy += step_y;
    }
  }
  return max_range_m;
}

double BeamModel::beamProbability(double range_m, double expected_m, double max_range_m) const {
  const BeamModelOptions& o = options_;
  double p = 0.0;
  const double z = range_m - expected_m;
  p += o.z_hit * std::exp(-0.5 * z * z / (o.sigma_hit_m * o.sigma_hit_m)) / (o.sigma_hit_m * std::sqrt(2.0 * kPi));
  if (range_m < expected_m && o.lambda_short > 0.0) p += o.z_short * o.lambda_short * std::exp(-o.lambda_short * range_m);
  if (range_m >= max_range_m) p += o.z_max;
  if (range_m < max_range_m) p += o.z_rand / max_range_m;
  return p;
}

double BeamModel::logLikelihood(const Pose2& T_map_base, const ScanBeams& beams) const {
  const Eigen::Vector2d origin = T_map_base * beams.origin_base.cast<double>();
  const double max_range = beams.range_max_m;
  double sum = 0.0;
  const auto add = [&](double range, double angle_base) {
    const double a = T_map_base.yaw() + angle_base;
    const double expected = castRay(map_, origin, Eigen::Vector2d(std::cos(a), std::sin(a)), max_range);
    sum += std::log(std::max(beamProbability(range, expected, max_range), 1e-12));
  };
  for (size_t i = 0; i < beams.ranges_m.size(); ++i) add(beams.ranges_m[i], beams.angles_base_rad[i]);
  for (float a : beams.max_range_angles_base_rad) add(max_range, a);
  return sum;
}

}  // namespace cairn::localization
