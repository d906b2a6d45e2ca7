#include "sensors/scan_preprocessing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "core/options_check.h"

namespace cairn::sensors {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

bool usable(const LaserScan& scan, size_t i) { return std::isfinite(scan.ranges_m[i]) && scan.ranges_m[i] > 0.0f; }

Eigen::Vector2d pointOf(const LaserScan& scan, size_t i) {
  const double r = scan.ranges_m[i];
  const double a = scan.angles_rad[i];
  return {r * std::cos(a), r * std::sin(a)};
}

int applyMask(LaserScan* scan, const std::vector<char>& remove) {
  int removed = 0;
  for (size_t i = 0; i < remove.size(); ++i) {
    if (remove[i] && usable(*scan, i)) {
      scan->ranges_m[i] = kNaN;
      ++removed;
    }
  }
  return removed;
}

}  // namespace

int removeInvalidBeams(LaserScan* scan, const RangeFilterOptions& options) {
  const double lo = std::max<double>(scan->range_min_m, options.min_range_m);
  const double hi = std::min<double>(scan->range_max_m, options.max_range_m);
  int removed = 0;
  for (size_t i = 0; i < scan->size(); ++i) {
    const float r = scan->ranges_m[i];
    const bool ok = std::isfinite(r) && std::isfinite(scan->angles_rad[i]) && r >= lo && r <= hi;
    if (!ok) {
      ++removed;
      // No return within range stays +inf (free space along the beam); anything else is NaN.
      const bool no_return = std::isfinite(scan->angles_rad[i]) && r > hi;
      scan->ranges_m[i] = no_return ? std::numeric_limits<float>::infinity() : kNaN;
    }
  }
  return removed;
}

int removeOccludedBeams(LaserScan* scan, const OcclusionFilterOptions& options) {
  if (!options.enabled) return 0;
  const int n = static_cast<int>(scan->size());
  std::vector<char> remove(scan->size(), 0);
  for (int i = 0; i + 1 < n; ++i) {
    if (!usable(*scan, i) || !usable(*scan, i + 1)) continue;
    const double jump = scan->ranges_m[i] - scan->ranges_m[i + 1];
    const double nearer = std::min(scan->ranges_m[i], scan->ranges_m[i + 1]);
    if (std::abs(jump) <= std::max(options.depth_jump_m, options.depth_jump_ratio * nearer)) continue;
    if (jump > 0.0) {  // beam i is the far side: it and beams before it
      for (int k = 0; k < options.neighbours && i - k >= 0; ++k) remove[i - k] = 1;
    } else {  // beam i+1 is the far side
      for (int k = 0; k < options.neighbours && i + 1 + k < n; ++k) remove[i + 1 + k] = 1;
    }
  }
  return applyMask(scan, remove);
}

int removeIsolatedBeams(LaserScan* scan, const IsolatedBeamFilterOptions& options) {
  if (!options.enabled) return 0;
  const int n = static_cast<int>(scan->size());
  std::vector<char> remove(scan->size(), 0);
  for (int i = 0; i < n; ++i) {
    if (!usable(*scan, i)) continue;
    const Eigen::Vector2d p = pointOf(*scan, i);
    int support = 0;
    for (int j = std::max(0, i - options.window); j <= std::min(n - 1, i + options.window); ++j) {
      if (j == i || !usable(*scan, j)) continue;
      const double dtheta = std::abs(static_cast<double>(scan->angles_rad[j]) - scan->angles_rad[i]);
      const double gap = std::max(options.gap_m, options.gap_ratio * scan->ranges_m[i] * dtheta);
      if ((pointOf(*scan, j) - p).norm() <= gap) ++support;
    }
    if (support < options.min_neighbours) remove[i] = 1;
  }
  return applyMask(scan, remove);
}

int removeParallelBeams(LaserScan* scan, const ParallelBeamFilterOptions& options) {
  if (!options.enabled) return 0;
  const int n = static_cast<int>(scan->size());
  const double min_sin = std::sin(options.min_incidence_deg * M_PI / 180.0);
  std::vector<char> remove(scan->size(), 0);
  for (int i = 0; i < n; ++i) {
    if (!usable(*scan, i)) continue;
    const bool before = i > 0 && usable(*scan, i - 1);
    const bool after = i + 1 < n && usable(*scan, i + 1);
    if (!before && !after) continue;
    const Eigen::Vector2d tangent =
        (after ? pointOf(*scan, i + 1) : pointOf(*scan, i)) - (before ? pointOf(*scan, i - 1) : pointOf(*scan, i));
    const double length = tangent.norm();
    if (length < 1e-9) continue;
    const Eigen::Vector2d beam(std::cos(scan->angles_rad[i]), std::sin(scan->angles_rad[i]));
    // sin of the angle between the beam and the surface.
    const double sin_incidence = std::abs(beam.x() * tangent.y() - beam.y() * tangent.x()) / length;
    if (sin_incidence < min_sin) remove[i] = 1;
  }
  return applyMask(scan, remove);
}

void PoseSource::add(Utime utime, const Pose2& T_odom_base) {
  if (!samples_.empty() && utime <= samples_.back().first) {
    ++rejected_;
    return;
  }
  samples_.emplace_back(utime, T_odom_base);
}

bool PoseSource::poseAt(Utime utime, double max_extrapolation_s, Pose2* T_odom_base) const {
  if (samples_.empty()) return false;
  if (utime < samples_.front().first) return false;
  if (utime >= samples_.back().first) {
    const double ahead_s = utimeToSeconds(utime - samples_.back().first);
    if (ahead_s == 0.0) {
      *T_odom_base = samples_.back().second;
      return true;
    }
    if (ahead_s > max_extrapolation_s || samples_.size() < 2) return false;
    const auto& a = samples_[samples_.size() - 2];
    const auto& b = samples_.back();
    const double t = 1.0 + static_cast<double>(utime - b.first) / static_cast<double>(b.first - a.first);
    *T_odom_base = a.second * Pose2::exp(a.second.between(b.second).log() * t);
    return true;
  }
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), utime,
                                   [](Utime u, const std::pair<Utime, Pose2>& s) { return u < s.first; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double t = static_cast<double>(utime - a.first) / static_cast<double>(b.first - a.first);
  *T_odom_base = Pose2::interpolate(a.second, b.second, t);
  return true;
}

void PoseSource::trimBefore(Utime utime) {
  auto it = std::lower_bound(samples_.begin(), samples_.end(), utime,
                             [](const std::pair<Utime, Pose2>& s, Utime u) { return s.first < u; });
  if (it == samples_.begin()) return;
  samples_.erase(samples_.begin(), it - 1);
}

DeskewResult deskewScan(LaserScan* scan, const PoseSource& poses, const Pose2& T_base_laser,
                        const DeskewOptions& options) {
  if (!options.enabled) return DeskewResult::kDisabled;
  if (scan->time_offset_s.size() != scan->size()) return DeskewResult::kNoPose;
  Pose2 T_odom_base0;
  if (!poses.poseAt(scan->utime, options.max_extrapolation_s, &T_odom_base0)) return DeskewResult::kNoPose;
  const double last_offset = scan->size() == 0 ? 0.0
                                               : *std::max_element(scan->time_offset_s.begin(), scan->time_offset_s.end());
  Pose2 unused;
  if (!poses.poseAt(scan->utime + secondsToUtime(last_offset), options.max_extrapolation_s, &unused)) {
    return DeskewResult::kNoPose;
  }
  const Pose2 T_laser0_odom = (T_odom_base0 * T_base_laser).inverse();
  for (size_t i = 0; i < scan->size(); ++i) {
    const double offset = scan->time_offset_s[i];
    scan->time_offset_s[i] = 0.0f;
    if (!usable(*scan, i) || offset == 0.0) continue;
    Pose2 T_odom_base;
    if (!poses.poseAt(scan->utime + secondsToUtime(offset), options.max_extrapolation_s, &T_odom_base)) {
      scan->ranges_m[i] = kNaN;  // cannot happen after the checks above, but never guess
      continue;
    }
    const Eigen::Vector2d p = T_laser0_odom * T_odom_base * T_base_laser * pointOf(*scan, i);
    scan->ranges_m[i] = static_cast<float>(p.norm());
    scan->angles_rad[i] = static_cast<float>(std::atan2(p.y(), p.x()));
  }
  return DeskewResult::kDone;
}

std::vector<float> computeCurvature(const LaserScan& scan, const CurvatureOptions& options) {
  const int n = static_cast<int>(scan.size());
  const int k = options.half_window;
  std::vector<float> curvature(scan.size(), kNaN);
  for (int i = k; i + k < n; ++i) {
    bool ok = true;
    for (int j = i - k; j <= i + k && ok; ++j) ok = usable(scan, j);
    if (!ok) continue;
    const Eigen::Vector2d p = pointOf(scan, i);
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double length = 0.0;
    for (int j = i - k; j <= i + k; ++j) {
      if (j == i) continue;
      const Eigen::Vector2d d = pointOf(scan, j) - p;
      sum += d;
      length += d.norm();
    }
    if (length > 1e-9) curvature[i] = static_cast<float>(sum.norm() / length);
  }
  return curvature;
}

ScanFeatures extractFeatures(const LaserScan& scan, const std::vector<float>& curvature, const Pose2& T_base_laser,
                             const FeatureOptions& options) {
  ScanFeatures features;
  std::vector<int> valid;
  for (size_t i = 0; i < scan.size() && i < curvature.size(); ++i) {
    if (std::isfinite(curvature[i])) valid.push_back(static_cast<int>(i));
  }
  const auto feature = [&](int i) {
    return FeaturePoint{T_base_laser * pointOf(scan, i), curvature[i], i};
  };
  std::vector<char> suppressed(scan.size(), 0);
  const size_t count = valid.size();
  for (int s = 0; s < options.sectors; ++s) {
    const size_t begin = count * s / options.sectors;
    const size_t end = count * (s + 1) / options.sectors;
    std::vector<int> sector(valid.begin() + begin, valid.begin() + end);
    // Highest curvature first; ties by beam index so the order never depends on sort internals.
    std::vector<int> by_curvature = sector;
    std::sort(by_curvature.begin(), by_curvature.end(), [&](int a, int b) {
      return curvature[a] != curvature[b] ? curvature[a] > curvature[b] : a < b;
    });
    int corners = 0;
    for (int i : by_curvature) {
      if (corners >= options.max_corners_per_sector || curvature[i] <= options.corner_threshold) break;
      if (suppressed[i]) continue;
      features.corners.push_back(feature(i));
      ++corners;
      const int lo = std::max(0, i - options.suppression_beams);
      const int hi = std::min(static_cast<int>(scan.size()) - 1, i + options.suppression_beams);
      for (int j = lo; j <= hi; ++j) suppressed[j] = 1;
    }
    int flats = 0;
    for (auto it = by_curvature.rbegin(); it != by_curvature.rend(); ++it) {
      const int i = *it;
      if (curvature[i] >= options.flat_threshold) break;
      if (options.max_flat_per_sector > 0 && flats >= options.max_flat_per_sector) break;
      features.flats.push_back(feature(i));
      ++flats;
    }
  }
  const auto byBeam = [](const FeaturePoint& a, const FeaturePoint& b) { return a.beam < b.beam; };
  std::sort(features.corners.begin(), features.corners.end(), byBeam);
  std::sort(features.flats.begin(), features.flats.end(), byBeam);
  return features;
}

std::vector<FeaturePoint> voxelFilter(const std::vector<FeaturePoint>& points, const VoxelFilterOptions& options) {
  if (!options.enabled) return points;
  struct Cell {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double curvature = 0.0;
    int count = 0;
    int beam = -1;
  };
  std::map<std::pair<int64_t, int64_t>, Cell> cells;
  for (const FeaturePoint& point : points) {
    const auto key = std::make_pair(static_cast<int64_t>(std::floor(point.p_base.x() / options.leaf_size_m)),
                                    static_cast<int64_t>(std::floor(point.p_base.y() / options.leaf_size_m)));
    Cell& cell = cells[key];
    cell.sum += point.p_base;
    cell.curvature += point.curvature;
    cell.beam = cell.count == 0 ? point.beam : -1;
    ++cell.count;
  }
  std::vector<FeaturePoint> out;
  out.reserve(cells.size());
  for (const auto& [key, cell] : cells) {
    out.push_back(FeaturePoint{cell.sum / cell.count, static_cast<float>(cell.curvature / cell.count), cell.beam});
  }
  return out;
}

ScanFeatures preprocessScan(LaserScan* scan, const PoseSource& poses, const Pose2& T_base_laser,
                            const ScanPreprocessingOptions& options, PreprocessingCounts* counts) {
  options::check(options, "scan preprocessing options");  // options built in code are checked as a config is
  PreprocessingCounts local;
  local.invalid = removeInvalidBeams(scan, options.range);
  local.isolated = removeIsolatedBeams(scan, options.isolated);
  local.occluded = removeOccludedBeams(scan, options.occlusion);
  local.parallel = removeParallelBeams(scan, options.parallel);
  local.deskew = deskewScan(scan, poses, T_base_laser, options.deskew);
  const std::vector<float> curvature = computeCurvature(*scan, options.curvature);
  ScanFeatures features = extractFeatures(*scan, curvature, T_base_laser, options.features);
  features.flats = voxelFilter(features.flats, options.voxel);
  if (counts) *counts = local;
  return features;
}

}  // namespace cairn::sensors
