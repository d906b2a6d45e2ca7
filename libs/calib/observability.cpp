#include "calib/observability.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace cairn::calib {

std::vector<double> weakDirectionPoints(const std::vector<LaserScan>& scans) {
  std::vector<double> out;
  out.reserve(scans.size());
  constexpr int kHalf = 3;              // neighbours on each side that fit a beam's surface
  constexpr double kMaxGapM = 0.3;      // a neighbour farther than this is another surface
  constexpr double kMaxFlatness = 0.1;  // smaller / larger spread of a straight surface
  std::vector<Eigen::Vector2d> points;
  std::vector<bool> valid;
  for (const LaserScan& scan : scans) {
    const size_t n = scan.size();
    points.assign(n, Eigen::Vector2d::Zero());
    valid.assign(n, false);
    for (size_t i = 0; i < n; ++i) {
      if (!scan.isValid(i)) continue;
      const double r = scan.ranges_m[i], a = scan.angles_rad[i];
      points[i] = Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
      valid[i] = true;
    }
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
    for (size_t i = 0; i < n; ++i) {
      if (!valid[i]) continue;
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
      int count = 0;
      for (long j = static_cast<long>(i) - kHalf; j <= static_cast<long>(i) + kHalf; ++j) {
        if (j < 0 || j >= static_cast<long>(n) || !valid[static_cast<size_t>(j)]) continue;
        const Eigen::Vector2d& p = points[static_cast<size_t>(j)];
        if ((p - points[i]).norm() > kMaxGapM) continue;
        sum += p;
        outer += p * p.transpose();
        ++count;
      }
      if (count < 4) continue;
      const Eigen::Vector2d mean = sum / count;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(outer / count - mean * mean.transpose());
      if (eigen.eigenvalues()[1] <= 0 || eigen.eigenvalues()[0] > kMaxFlatness * eigen.eigenvalues()[1]) continue;
      const Eigen::Vector2d normal = eigen.eigenvectors().col(0);
      information += normal * normal.transpose();
    }
    out.push_back(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(information).eigenvalues()[0]);
  }
  return out;
}

void markUnconstrainedTranslation(std::vector<Window>* windows, const std::vector<double>& scan_times_s,
                                  const std::vector<double>& weak_points, double min_points,
                                  double max_unconstrained_fraction) {
  for (Window& w : *windows) {
    const auto begin = std::lower_bound(scan_times_s.begin(), scan_times_s.end(), w.t0_s - 1e-6);
    const auto end = std::upper_bound(scan_times_s.begin(), scan_times_s.end(), w.t1_s + 1e-6);
    int scans = 0, weak = 0;
    for (auto it = begin; it != end; ++it) {
      ++scans;
      weak += weak_points[static_cast<size_t>(it - scan_times_s.begin())] < min_points ? 1 : 0;
    }
    w.translation_constrained = scans == 0 || weak <= max_unconstrained_fraction * scans;
  }
}

}  // namespace cairn::calib
