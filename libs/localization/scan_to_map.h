#pragma once

#include <memory>

#include "localization/localization_map.h"
#include "localization/localizer.h"
#include "mapping/ceres_scan_matcher.h"
#include "mapping/fast_correlative_scan_matcher.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data.h"
#include "mapping/real_time_correlative_scan_matcher.h"

namespace cairn::localization {

struct ScanToMapOptions {
  bool use_real_time_matcher = true;
  mapping::RealTimeCorrelativeScanMatcherOptions real_time;
  mapping::CeresScanMatcherOptions ceres;
  // Relocalization near the last pose first, then over the whole map.
  mapping::FastCorrelativeScanMatcherOptions relocalization;
  int global_branch_and_bound_depth = 7;
  mapping::AdaptiveVoxelFilterOptions voxel_filter;
  double min_score = 0.4;            // a match below this is poor
  int lost_after_poor_matches = 5;   // consecutive poor matches: lost, relocalize
  double relocalization_min_score = 0.5;
  int relocalize_every_n_scans = 10;  // while lost: branch and bound over a large map is costly
  double min_sigma_xy_m = 0.01;      // covariance floor
  double min_sigma_yaw_rad = 0.005;
  template <class V> void visit(V& v) {
    v("use_real_time_matcher", use_real_time_matcher);
    v("real_time", real_time);
    v("ceres", ceres);
    v("relocalization", relocalization);
    v("global_branch_and_bound_depth", global_branch_and_bound_depth, options::Range(1, 12));
    v("voxel_filter", voxel_filter);
    v("min_score", min_score, options::Range(0.0, 1.0));
    v("lost_after_poor_matches", lost_after_poor_matches, options::Range(1, 100000));
    v("relocalization_min_score", relocalization_min_score, options::Range(0.0, 1.0));
    v("relocalize_every_n_scans", relocalize_every_n_scans, options::Range(1, 100000));
    v("min_sigma_xy_m", min_sigma_xy_m, options::Range(0.0, 100.0));
    v("min_sigma_yaw_rad", min_sigma_yaw_rad, options::Range(0.0, 10.0));
  }
};

// Cartographer's pure localization, reduced to one frozen map: each scan is matched
// against the map from the odometry prediction (real-time correlative search, then
// Ceres refinement); after lost_after_poor_matches poor matches in a row the robot is
// lost and branch-and-bound searches near the last pose, then the whole map.
class ScanToMap : public Localizer {
 public:
  ScanToMap(const ScanToMapOptions& options, LocalizationMap map, UpdateGate gate);

  bool setInitialPose(const Pose2& T_map_base, const Eigen::Matrix3d& covariance) override;
  void startGlobalLocalization() override;
  bool addScan(Utime utime, const Pose2& T_odom_base, const ScanBeams& scan) override;
  LocalizationEstimate estimate() const override;
  LocalizerStatus status() const override { return status_; }
  const char* algorithm() const override { return "scan_to_map"; }

  // Mean map probability under the points placed at T_map_base.
  double score(const Pose2& T_map_base, const mapping::PointCloud& points_base) const;

 private:
  bool relocalize(const mapping::PointCloud& points, const Pose2& T_odom_base);
  void accept(Utime utime, const Pose2& T_map_base, const Pose2& T_odom_base, const mapping::PointCloud& points);
  Eigen::Matrix3d laplaceCovariance(const Pose2& T_map_base, const mapping::PointCloud& points) const;

  ScanToMapOptions options_;
  LocalizationMap map_;
  UpdateGate gate_;
  mapping::ProbabilityGrid grid_;
  mapping::RealTimeCorrelativeScanMatcher real_time_;
  mapping::CeresScanMatcher ceres_;
  std::unique_ptr<mapping::FastCorrelativeScanMatcher> local_search_;
  std::unique_ptr<mapping::FastCorrelativeScanMatcher> global_search_;
  bool have_update_ = false;
  Pose2 T_odom_last_update_;
  Pose2 T_odom_latest_;
  Utime latest_utime_ = 0;
  int poor_matches_ = 0;
  int scans_since_relocalization_ = 0;
  LocalizationEstimate estimate_;
  LocalizerStatus status_;
};

}  // namespace cairn::localization
