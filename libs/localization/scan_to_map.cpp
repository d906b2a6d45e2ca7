#include "localization/scan_to_map.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/options_check.h"
#include "localization/map_grid.h"

namespace cairn::localization {
namespace {

mapping::FastCorrelativeScanMatcherOptions wholeMap(const LocalizationMap& map, int depth) {
  mapping::FastCorrelativeScanMatcherOptions o;
  o.linear_search_window_m = 0.5 * std::max(map.width, map.height) * map.resolution_m;
  o.angular_search_window_deg = 180.0;
  o.branch_and_bound_depth = depth;
  return o;
}

}  // namespace

ScanToMap::ScanToMap(const ScanToMapOptions& options, LocalizationMap map, UpdateGate gate)
    : options_(options::checked(options, "scan-to-map options")),
      map_(std::move(map)),
      gate_(gate),
      grid_(toProbabilityGrid(map_)),
      real_time_(options.real_time),
      ceres_(options.ceres),
      local_search_(std::make_unique<mapping::FastCorrelativeScanMatcher>(grid_, options.relocalization)),
      global_search_(std::make_unique<mapping::FastCorrelativeScanMatcher>(
          grid_, wholeMap(map_, options.global_branch_and_bound_depth))) {}

double ScanToMap::score(const Pose2& T_map_base, const mapping::PointCloud& points_base) const {
  return mapping::meanProbability(grid_, points_base, T_map_base);
}

Eigen::Matrix3d ScanToMap::laplaceCovariance(const Pose2& T_map_base, const mapping::PointCloud& points) const {
  // Each point's map probability taken as its likelihood: the curvature of the negative
  // log likelihood along each axis, by central differences one cell (or ~1 degree) wide.
  const auto cost = [&](const Pose2& T) {
    double c = 0.0;
    for (const auto& p : points) {
      const Eigen::Vector2d q = T * p.cast<double>();
      c -= std::log(grid_.probability(grid_.cellIndex(q.cast<float>())));
    }
    return c;
  };
  const double c0 = cost(T_map_base);
  const double steps[3] = {map_.resolution_m, map_.resolution_m, 0.02};
  const double floors[3] = {options_.min_sigma_xy_m, options_.min_sigma_xy_m, options_.min_sigma_yaw_rad};
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[i] = steps[i];
    const Eigen::Vector3d v = T_map_base.vector();
    const double plus = cost(Pose2(v.x() + d.x(), v.y() + d.y(), v.z() + d.z()));
    const double minus = cost(Pose2(v.x() - d.x(), v.y() - d.y(), v.z() - d.z()));
    const double curvature = std::max((plus - 2.0 * c0 + minus) / (steps[i] * steps[i]), 1e-6);
    covariance(i, i) = std::max(1.0 / curvature, floors[i] * floors[i]);
  }
  return covariance;
}

bool ScanToMap::setInitialPose(const Pose2& T_map_base, const Eigen::Matrix3d& covariance) {
  std::string problem;
  if (!checkInitialPose(T_map_base, covariance, map_.isFreeAt(T_map_base.x(), T_map_base.y()), &problem)) {
    ++status_.num_rejected_initial_poses;
    status_.last_problem = problem;
    return false;
  }
  estimate_.valid = true;
  estimate_.T_map_base = T_map_base;
  estimate_.covariance = covariance;
  estimate_.T_map_odom = T_map_base * T_odom_latest_.inverse();
  have_update_ = false;
  poor_matches_ = 0;
  status_.state = LocalizerState::kTracking;
  status_.lost = false;
  return true;
}

void ScanToMap::startGlobalLocalization() {
  status_.state = LocalizerState::kGlobal;
  status_.lost = true;
  have_update_ = false;
  scans_since_relocalization_ = 0;
}

void ScanToMap::accept(Utime utime, const Pose2& T_map_base, const Pose2& T_odom_base,
                       const mapping::PointCloud& points) {
  estimate_.valid = true;
  estimate_.stale = false;
  estimate_.utime = utime;
  estimate_.T_map_base = T_map_base;
  estimate_.T_map_odom = T_map_base * T_odom_base.inverse();
  estimate_.covariance = laplaceCovariance(T_map_base, points);
  T_odom_last_update_ = T_odom_base;
  have_update_ = true;
  ++status_.num_updates;
}

bool ScanToMap::relocalize(const mapping::PointCloud& points, const Pose2& T_odom_base) {
  mapping::ScanMatchResult found;
  if (estimate_.valid) {
    found = local_search_->match(estimate_.T_map_odom * T_odom_base, points, options_.relocalization_min_score);
  }
  if (!found.found) {
    const Eigen::Vector2d center = map_.center();
    found = global_search_->match(Pose2(center, 0.0), points, options_.relocalization_min_score);
  }
  if (!found.found) return false;
  const auto refined = ceres_.match(found.T_grid_node.translation(), found.T_grid_node, points, grid_);
  const Pose2 T = score(refined.T_grid_node, points) >= score(found.T_grid_node, points) ? refined.T_grid_node
                                                                                           : found.T_grid_node;
  status_.score = score(T, points);
  // The tracking step of this same scan starts from the found pose.
  estimate_.valid = true;
  estimate_.T_map_odom = T * T_odom_base.inverse();
  have_update_ = false;
  if (status_.state == LocalizerState::kLost) ++status_.num_recoveries;
  status_.state = LocalizerState::kTracking;
  status_.lost = false;
  poor_matches_ = 0;
  return true;
}

bool ScanToMap::addScan(Utime utime, const Pose2& T_odom_base, const ScanBeams& scan) {
  // An initial pose set before any scan had no odometry to anchor map->odom: the first scan's.
  if (status_.num_scans == 0 && estimate_.valid) estimate_.T_map_odom = estimate_.T_map_base * T_odom_base.inverse();
  T_odom_latest_ = T_odom_base;
  latest_utime_ = utime;
  if (!admitScan(scan, &status_, &estimate_)) return false;
  const mapping::PointCloud points = mapping::adaptiveVoxelFilter(scan.endpoints_base, options_.voxel_filter);
  if (status_.state != LocalizerState::kTracking) {
    // The first scan after losing the pose searches at once, then every n-th.
    if (scans_since_relocalization_++ % options_.relocalize_every_n_scans != 0) return false;
    if (!relocalize(points, T_odom_base)) return false;
    scans_since_relocalization_ = 0;
  }
  if (have_update_ && status_.state == LocalizerState::kTracking && !gate_.due(T_odom_last_update_, T_odom_base)) {
    return false;
  }
  const Pose2 prior = estimate_.T_map_odom * T_odom_base;
  Pose2 start = prior;
  if (options_.use_real_time_matcher) {
    const mapping::ScanMatchResult rt = real_time_.match(prior, points, grid_);
    if (rt.found) start = rt.T_grid_node;
  }
  const mapping::CeresScanMatchResult refined = ceres_.match(start.translation(), start, points, grid_);
  const double s = score(refined.T_grid_node, points);
  status_.score = s;
  if (s >= options_.min_score) {
    poor_matches_ = 0;
    accept(utime, refined.T_grid_node, T_odom_base, points);
    return true;
  }
  // A poor match: keep the odometry prediction, and give up on the pose after a few.
  if (++poor_matches_ >= options_.lost_after_poor_matches) {
    status_.state = LocalizerState::kLost;
    status_.lost = true;
    status_.last_problem = "scan matches poorly: relocalizing";
    scans_since_relocalization_ = 0;
  }
  return false;
}

LocalizationEstimate ScanToMap::estimate() const {
  LocalizationEstimate e = estimate_;
  e.utime = latest_utime_;
  e.T_map_base = e.T_map_odom * T_odom_latest_;
  return e;
}

}  // namespace cairn::localization
