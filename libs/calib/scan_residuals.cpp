#include "calib/scan_residuals.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Eigenvalues>

namespace cairn::calib {
namespace {

struct MapPoint {
  Eigen::Vector2d p;
  int64_t bucket;
};

int64_t cellKey(int64_t ix, int64_t iy) {
  return static_cast<int64_t>((static_cast<uint64_t>(ix) << 32) ^ (static_cast<uint64_t>(iy) & 0xffffffffULL));
}

struct PlacedScan {
  const LaserScan* scan;
  Pose2 T_map_laser;
  double t_s;
};

// The reference pose of each scan, matched by time (SLAM may have dropped scans).
std::vector<PlacedScan> placeScans(const std::vector<LaserScan>& scans, const std::vector<TimedPose>& reference,
                                   Utime epoch, double shift_s, const Pose2& T_base_laser) {
  std::vector<PlacedScan> out;
  size_t j = 0;
  for (const LaserScan& scan : scans) {
    const double t = utimeToSeconds(scan.utime - epoch) + shift_s;
    while (j + 1 < reference.size() && reference[j + 1].t_s <= t + 1e-4) ++j;
    if (reference.empty() || std::abs(reference[j].t_s - t) > 1e-4) continue;
    out.push_back({&scan, reference[j].pose * T_base_laser, t});
  }
  return out;
}

template <class F> void forEachEndpoint(const PlacedScan& s, const RangeModel& range, int beam_stride, F&& f) {
  const LaserScan& scan = *s.scan;
  for (size_t i = 0; i < scan.size(); i += static_cast<size_t>(beam_stride)) {
    if (!scan.isValid(i)) continue;
    const double r = range.scale * scan.ranges_m[i] + range.bias_m;
    const double a = scan.angles_rad[i];
    f(s.T_map_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
  }
}

}  // namespace

std::vector<ScanResidualFigures> scanToMapResiduals(const std::vector<LaserScan>& scans,
                                                    const std::vector<TimedPose>& reference, Utime epoch,
                                                    double scan_time_shift_s, const Pose2& T_base_laser,
                                                    const RangeModel& range,
                                                    const std::vector<std::pair<double, double>>& intervals,
                                                    const ScanResidualOptions& options) {
  std::vector<ScanResidualFigures> out(intervals.size());
  const std::vector<PlacedScan> placed = placeScans(scans, reference, epoch, scan_time_shift_s, T_base_laser);
  if (placed.empty()) return out;
  const double cell = options.neighbour_radius_m;
  std::unordered_map<int64_t, std::vector<MapPoint>> grid;
  std::unordered_set<int64_t> voxels;
  for (const PlacedScan& s : placed) {
    const int64_t bucket = static_cast<int64_t>(std::floor(s.t_s / options.bucket_s));
    forEachEndpoint(s, range, 1, [&](const Eigen::Vector2d& p) {
      const int64_t vx = static_cast<int64_t>(std::floor(p.x() / options.voxel_m));
      const int64_t vy = static_cast<int64_t>(std::floor(p.y() / options.voxel_m));
      // (vx, vy, bucket) hashed into one key; a rare collision only thins one more point.
      const int64_t voxel = cellKey(vx, vy) * 1000003LL + bucket;
      if (!voxels.insert(voxel).second) return;
      const int64_t cx = static_cast<int64_t>(std::floor(p.x() / cell));
      const int64_t cy = static_cast<int64_t>(std::floor(p.y() / cell));
      grid[cellKey(cx, cy)].push_back({p, bucket});
    });
  }
  const double radius2 = options.neighbour_radius_m * options.neighbour_radius_m;
  const double cap2 = options.max_residual_m * options.max_residual_m;
  for (size_t k = 0; k < intervals.size(); ++k) {
    ScanResidualFigures& figures = out[k];
    double sum2 = 0.0, sum_abs = 0.0;
    int queried = 0;
    for (const PlacedScan& s : placed) {
      if (s.t_s < intervals[k].first || s.t_s > intervals[k].second) continue;
      if (queried++ % options.scan_stride != 0) continue;
      ++figures.scans;
      const int64_t bucket = static_cast<int64_t>(std::floor(s.t_s / options.bucket_s));
      forEachEndpoint(s, range, options.beam_stride, [&](const Eigen::Vector2d& q) {
        ++figures.beams;
        const int64_t cx = static_cast<int64_t>(std::floor(q.x() / cell));
        const int64_t cy = static_cast<int64_t>(std::floor(q.y() / cell));
        int n = 0;
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
        for (int64_t dx = -1; dx <= 1; ++dx) {
          for (int64_t dy = -1; dy <= 1; ++dy) {
            const auto it = grid.find(cellKey(cx + dx, cy + dy));
            if (it == grid.end()) continue;
            for (const MapPoint& m : it->second) {
              if (std::llabs(m.bucket - bucket) <= 1) continue;
              const Eigen::Vector2d d = m.p - q;
              if (d.squaredNorm() > radius2) continue;
              ++n;
              sum += d;
              outer += d * d.transpose();
            }
          }
        }
        if (n < options.min_neighbours) return;
        // The line through the neighbours (relative to q): its normal is the covariance's
        // eigenvector of the smaller eigenvalue, and q's distance is |n . mean|.
        const Eigen::Vector2d mean = sum / n;
        const Eigen::Matrix2d covariance = outer / n - mean * mean.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
        const double e = std::abs(eigen.eigenvectors().col(0).dot(mean));
        ++figures.with_neighbours;
        figures.truncated_sum_m2 += std::min(e * e, cap2);
        if (e > options.max_residual_m) return;
        ++figures.matched;
        sum2 += e * e;
        sum_abs += e;
      });
    }
    if (figures.matched > 0) {
      figures.rms_m = std::sqrt(sum2 / figures.matched);
      figures.mean_abs_m = sum_abs / figures.matched;
    }
  }
  return out;
}

ScanResidualFigures scanToMapResiduals(const std::vector<LaserScan>& scans, const std::vector<TimedPose>& reference,
                                       Utime epoch, double scan_time_shift_s, const Pose2& T_base_laser,
                                       const RangeModel& range, double t_from_s, double t_to_s,
                                       const ScanResidualOptions& options) {
  return scanToMapResiduals(scans, reference, epoch, scan_time_shift_s, T_base_laser, range, {{t_from_s, t_to_s}},
                            options)
      .front();
}

RangeBiasFit fitRangeBias(const std::vector<LaserScan>& scans, const std::vector<TimedPose>& reference, Utime epoch,
                          double scan_time_shift_s, const Pose2& T_base_laser, double split_s,
                          const ScanResidualOptions& options, double max_bias_m) {
  RangeBiasFit fit;
  if (reference.size() < 2) return fit;
  const double t0 = reference.front().t_s - 1.0, t1 = reference.back().t_s + 1.0;
  const std::vector<std::pair<double, double>> both{{t0, split_s}, {split_s, t1}};
  auto evaluate = [&](double b) {
    return scanToMapResiduals(scans, reference, epoch, scan_time_shift_s, T_base_laser, {1.0, b}, both, options);
  };
  // The truncated squares per beam, on a fixed set of beams (those with a line at b = 0)
  // so that the figure does not improve by losing beams.
  const std::vector<ScanResidualFigures> at_zero = evaluate(0.0);
  if (at_zero[0].with_neighbours < 100 || at_zero[1].with_neighbours < 100) return fit;
  auto trainCost = [&](const std::vector<ScanResidualFigures>& f) {
    const double cap2 = options.max_residual_m * options.max_residual_m;
    const int lost = std::max(0, at_zero[0].with_neighbours - f[0].with_neighbours);
    return (f[0].truncated_sum_m2 + lost * cap2) / at_zero[0].with_neighbours;
  };
  // Golden-section search.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = -max_bias_m, b = max_bias_m;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = trainCost(evaluate(c)), fd = trainCost(evaluate(d));
  for (int i = 0; i < 18; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = trainCost(evaluate(c));
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = trainCost(evaluate(d));
    }
  }
  const double correction = 0.5 * (a + b);
  fit.bias_m = -correction;
  const std::vector<ScanResidualFigures> at_fit = evaluate(correction);
  const double n = at_zero[0].with_neighbours;
  const double s0 = trainCost(at_zero), s1 = trainCost(at_fit);
  fit.delta_bic = n * std::log(std::max(s1, 1e-18) / std::max(s0, 1e-18)) + std::log(n);
  fit.heldout_before = at_zero[1];
  fit.heldout_after = at_fit[1];
  fit.heldout_improvement =
      at_zero[1].truncated_sum_m2 > 0 ? 1.0 - at_fit[1].truncated_sum_m2 / at_zero[1].truncated_sum_m2 : 0.0;
  // Standard deviation from the curvature: var = 2 sigma^2 / S'' with S the sum of squares.
  const double h = 0.005;
  const double sp = trainCost(evaluate(correction + h)), sm = trainCost(evaluate(correction - h));
  const double curvature = n * (sp + sm - 2.0 * s1) / (h * h);
  fit.stddev_m = curvature > 0 ? std::sqrt(2.0 * s1 / curvature) : std::numeric_limits<double>::quiet_NaN();
  fit.valid = true;
  return fit;
}

}  // namespace cairn::calib
