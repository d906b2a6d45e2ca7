#pragma once

#include <optional>

#include "mapping/ceres_scan_matcher.h"
#include "mapping/motion_filter.h"
#include "mapping/pose_graph.h"
#include "mapping/real_time_correlative_scan_matcher.h"
#include "mapping/scan_to_scan_matcher.h"
#include "mapping/submap.h"

namespace cairn::mapping {

// Cartographer's trajectory_builder_2d defaults, except that online correlative matching is
// on (the Ceres match's initial guess) and the Ceres weights (below).
// Guesses searched besides the odometry prediction, for odometry that fails in ways real
// logs show: it stalls and then jumps (MIT CSAIL), or reports speed without its sign when
// the robot backs up (Freiburg 079). The best correlative score wins.
struct ExtraPrediction {
  bool enabled = true;
  double min_score_gain = 0.1;  // it must beat the prediction's correlative score by this
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("min_score_gain", min_score_gain, options::Range(0.0, 1.0));
  }
};

struct ExtraPredictionOptions {
  ExtraPrediction constant_velocity{true, 0.1};   // the last two scans' motion continued
  ExtraPrediction no_motion{false, 0.1};          // the last pose
  ExtraPrediction reversed_odometry{true, 0.02};  // the odometry step with its translation reversed
  // A guess that would change the velocity of the last scans faster than this is not
  // physical and is not searched (a corridor scores a reversed step almost as well as the
  // true one; a real robot that backs up slows down first). Reversing at 1.2 m/s within
  // one 0.2 s scan period (MIT CSAIL's false reversals) needs about 12 m/s^2; scan-matching
  // jitter while turning on the spot (Freiburg 079) reaches about 6 (a limit of 3 breaks it).
  double max_acceleration_mps2 = 8.0;
  // A guess that wins must also score this much better than the poses half its distance to
  // the prediction ahead of it and behind it. Where it does not, the scan cannot tell poses
  // along that line apart (a corridor along the step): its gain is noise and the prediction
  // stays. On Intel, whose scan and odometry stamps are arrival times, extra guesses
  // otherwise win along corridors and shift a stretch of the map by up to 2 m: those stand
  // out by at most 0.05, the reversals of Freiburg 079's back-ups by at least 0.097.
  double min_distinctness = 0.07;
  template <class V> void visit(V& v) {
    v("constant_velocity", constant_velocity);
    v("no_motion", no_motion);
    v("reversed_odometry", reversed_odometry);
    v("max_acceleration_mps2", max_acceleration_mps2, options::AtLeast(0.0));
    v("min_distinctness", min_distinctness, options::Range(0.0, 1.0));
  }
};

// A guess searched besides the prediction, and the score gain it needs to win.
struct AlternativePrediction {
  Pose2 T_local_base;
  double min_score_gain = 0.0;
};

struct LocalSlamOptions {
  double min_range_m = 0.0;
  double max_range_m = 30.0;
  double missing_data_ray_length_m = 5.0;
  double voxel_filter_size_m = 0.025;
  AdaptiveVoxelFilterOptions adaptive_voxel_filter;
  AdaptiveVoxelFilterOptions loop_closure_adaptive_voxel_filter{0.9, 100, 50.0};
  bool use_online_correlative_scan_matching = true;
  ExtraPredictionOptions extra_predictions;  // needs the online correlative matcher
  RealTimeCorrelativeScanMatcherOptions real_time_correlative_scan_matcher;
  // Translation weight 2 and rotation weight 20, not Cartographer's 10 and 40: those keep the
  // odometry's along-track step where the scan sees the motion (MIT CSAIL's odometry is 6%
  // short there, Intel's is stamped by arrival) and the correlative search's angle step.
  CeresScanMatcherOptions ceres_scan_matcher{1.0, 2.0, 20.0, 20};
  ScanToScanMatcherOptions scan_to_scan_matcher;  // consecutive nodes' relative pose for the pose graph
  MotionFilterOptions motion_filter;
  SubmapOptions submaps;
  template <class V> void visit(V& v) {
    v("min_range_m", min_range_m, options::AtLeast(0.0));
    v("max_range_m", max_range_m, options::AtLeast(0.01));
    v("missing_data_ray_length_m", missing_data_ray_length_m, options::AtLeast(0.0));
    v("voxel_filter_size_m", voxel_filter_size_m, options::Range(0.001, 1.0));
    v("adaptive_voxel_filter", adaptive_voxel_filter);
    v("loop_closure_adaptive_voxel_filter", loop_closure_adaptive_voxel_filter);
    v("use_online_correlative_scan_matching", use_online_correlative_scan_matching);
    v("extra_predictions", extra_predictions);
    v("real_time_correlative_scan_matcher", real_time_correlative_scan_matcher);
    v("ceres_scan_matcher", ceres_scan_matcher);
    v("scan_to_scan_matcher", scan_to_scan_matcher);
    v("motion_filter", motion_filter);
    v("submaps", submaps);
  }
  bool isValid(std::string* error) const {
    if (min_range_m < max_range_m) return true;
    *error = "min_range_m must be below max_range_m";
    return false;
  }
};

struct LocalSlamResult {
  bool matched = false;  // false: no points to match, the prediction was kept
  Pose2 T_local_base;
  double match_score = 0.0;
  bool extra_prediction_taken = false;  // an extra guess won over the prediction
  int extra_predictions_indistinct = 0;  // guesses that beat the prediction but were not distinct
  bool scan_to_scan_rejected = false;    // a node whose scan-to-scan match was not trusted
  std::optional<NodeInsertion> insertion;  // set when the scan passed the motion filter
};

// Range filtering, scan matching against the older active submap (correlative search,
// then Ceres) and insertion into the active submaps of the scans the motion filter passes.
class LocalSlam {
 public:
  explicit LocalSlam(const LocalSlamOptions& options);

  // `scan_base`: origin = sensor position, points in the base frame. `alternatives` are
  // other predictions (e.g. constant velocity when odometry stalls or jumps): where one lies
  // outside the correlative window around `predicted`, it is searched too and the better
  // score wins.
  LocalSlamResult addScan(Utime utime, const RangeData& scan_base, const Pose2& predicted_T_local_base,
                          const std::vector<AlternativePrediction>& alternatives = {});
  const ActiveSubmaps& activeSubmaps() const { return active_submaps_; }

  // Persistence (map_state.h): local SLAM restored from a saved state, and what it saves.
  LocalSlam(const LocalSlamOptions& options, const MotionFilterState& motion_filter, ActiveSubmaps active_submaps,
            std::optional<NodeScan> last_node);
  MotionFilterState motionFilterState() const { return motion_filter_.state(); }
  const std::optional<NodeScan>& lastNode() const { return last_node_; }

  // Returns beyond max range become misses; misses are cut to missing_data_ray_length_m.
  RangeData filterRanges(const RangeData& scan_base) const;

 private:
  // Sets result->T_local_base, match_score and the extra-guess fields.
  void match(const Pose2& predicted_T_local_base, const std::vector<AlternativePrediction>& alternatives,
             const PointCloud& points_base, LocalSlamResult* result) const;

  LocalSlamOptions options_;
  RealTimeCorrelativeScanMatcher real_time_matcher_;
  CeresScanMatcher ceres_matcher_;
  ScanToScanMatcher scan_to_scan_matcher_;
  MotionFilter motion_filter_;
  ActiveSubmaps active_submaps_;
  std::optional<NodeScan> last_node_;  // the reference for the next node's scan-to-scan match
};

}  // namespace cairn::mapping
