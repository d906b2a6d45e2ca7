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
  Pose2 T_map_base;
  Eigen::Vector3d twist;  // of the base during the sweep
  double t_s;
};

// The reference pose of each scan, matched by time (SLAM may have dropped scans).
std::vector<PlacedScan> placeScans(const std::vector<LaserScan>& scans, const std::vector<TimedPose>& reference,
                                   Utime epoch, double shift_s, const std::vector<Eigen::Vector3d>* twists) {
  std::vector<PlacedScan> out;
  size_t j = 0;
  for (size_t k = 0; k < scans.size(); ++k) {
    const LaserScan& scan = scans[k];
    const double t = utimeToSeconds(scan.utime - epoch) + shift_s;
    while (j + 1 < reference.size() && reference[j + 1].t_s <= t + 1e-4) ++j;
    if (reference.empty() || std::abs(reference[j].t_s - t) > 1e-4) continue;
    const Eigen::Vector3d twist = twists && k < twists->size() ? (*twists)[k] : Eigen::Vector3d::Zero();
    out.push_back({&scan, reference[j].pose, twist, t});
  }
  return out;
}

// Every valid endpoint in the map; with a sweep, beam i was captured (i / (n - 1) - 1/2)
// * sweep_s after the scan's mean capture time, the base moving at its twist.
template <class F>
void forEachEndpoint(const PlacedScan& s, const Pose2& T_base_laser, const ScanModel& model, int beam_stride, F&& f) {
  const LaserScan& scan = *s.scan;
  const Pose2 T_map_laser = s.T_map_base * T_base_laser;
  const bool sweep = model.sweep_s != 0.0 && scan.size() > 1;
  const double last = static_cast<double>(scan.size() - 1);
  for (size_t i = 0; i < scan.size(); i += static_cast<size_t>(beam_stride)) {
    if (!scan.isValid(i)) continue;
    const double r = model.scale * scan.ranges_m[i] + model.bias_m;
    const double a = scan.angles_rad[i];
    const Eigen::Vector2d p(r * std::cos(a), r * std::sin(a));
    if (!sweep) {
      f(T_map_laser * p);
      continue;
    }
    const double dt = (static_cast<double>(i) / last - 0.5) * model.sweep_s;
    f(s.T_map_base * Pose2::exp(dt * s.twist) * T_base_laser * p);
  }
}

}  // namespace

std::vector<ScanResidualFigures> scanToMapResiduals(const std::vector<LaserScan>& scans,
                                                    const std::vector<TimedPose>& reference, Utime epoch,
                                                    double scan_time_shift_s, const Pose2& T_base_laser,
                                                    const ScanModel& model,
                                                    const std::vector<std::pair<double, double>>& intervals,
                                                    const ScanResidualOptions& options,
                                                    const std::vector<Eigen::Vector3d>* twists) {
  std::vector<ScanResidualFigures> out(intervals.size());
  const std::vector<PlacedScan> placed = placeScans(scans, reference, epoch, scan_time_shift_s, twists);
  if (placed.empty()) return out;
  const double cell = options.neighbour_radius_m;
  std::unordered_map<int64_t, std::vector<MapPoint>> grid;
  std::unordered_set<int64_t> voxels;
  for (const PlacedScan& s : placed) {
    const int64_t bucket = static_cast<int64_t>(std::floor(s.t_s / options.bucket_s));
    forEachEndpoint(s, T_base_laser, model, 1, [&](const Eigen::Vector2d& p) {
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
      ScanCost cost{s.t_s, 0.0, 0};
      const int64_t bucket = static_cast<int64_t>(std::floor(s.t_s / options.bucket_s));
      forEachEndpoint(s, T_base_laser, model, options.beam_stride, [&](const Eigen::Vector2d& q) {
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
        ++cost.with_neighbours;
        cost.truncated_sum_m2 += std::min(e * e, cap2);
        if (e > options.max_residual_m) return;
        ++figures.matched;
        sum2 += e * e;
        sum_abs += e;
      });
      figures.per_scan.push_back(cost);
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
                                       const ScanModel& model, double t_from_s, double t_to_s,
                                       const ScanResidualOptions& options, const std::vector<Eigen::Vector3d>* twists) {
  return scanToMapResiduals(scans, reference, epoch, scan_time_shift_s, T_base_laser, model, {{t_from_s, t_to_s}},
                            options, twists)
      .front();
}

}  // namespace cairn::calib
