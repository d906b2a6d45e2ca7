#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "mapping/local_slam.h"
#include "mapping/mapper_interface.h"
#include "particle_slam/particle_filter.h"

namespace cairn::particle_slam {

// When a scan runs a filter step (GMapping's linearUpdate, angularUpdate, temporalUpdate):
// after the odometry has travelled linear_update_m or turned angular_update_rad in total
// since the last step, or temporal_update_s has passed (a negative value turns that off).
// match_between_steps: every other scan is matched once against the best particle's map
// from its odometry guess, so that its pose does not carry the odometry's error since the
// last step (GMapping places them by odometry alone: false).
struct UpdateGateOptions {
  double linear_update_m = 1.0;
  double angular_update_rad = 0.5;
  double temporal_update_s = -1.0;
  bool match_between_steps = true;
  double refine_sigma = 0.0;  // m^2; > 0: the between-step match is then refined with this score sigma
  // And then (iterations > 0) refined to sub-cell precision on point-to-line distances.
  LineRefinementOptions refine_lines;
  template <class V> void visit(V& v) {
    v("linear_update_m", linear_update_m, options::Range(0.0, 1000.0));
    v("angular_update_rad", angular_update_rad, options::Range(0.0, 100.0));
    v("temporal_update_s", temporal_update_s, options::Range(-1.0, 1e6));
    v("match_between_steps", match_between_steps);
    v("refine_sigma", refine_sigma, options::Range(0.0, 10.0));
    v("refine_lines", refine_lines);
  }
};

// Odometry increments tried besides the measured one at every scan, for odometry that
// fails in ways real logs show (as graph SLAM's extra_predictions): it reports speed
// without its sign when the robot backs up (Freiburg 079), or stalls and then jumps. Each
// guess is matched against the best particle's map from the previous scan's pose; one whose
// score per beam beats the measured increment's by min_score_gain replaces it for every
// particle (their motion-model draws and the step's increment).
// max_acceleration_mps2 (0: off): a guess whose velocity differs from the previous scan's
// increment by more than this times the scan period is not tried, as in graph SLAM. MIT
// CSAIL's corridors let the match slide 0.2-0.4 m back at 1.3 m/s, which reads as a
// reversal (13 m/s^2); Freiburg 079 backs up slowly.
struct RbpfExtraPredictionOptions {
  mapping::ExtraPrediction reversed_odometry{true, 0.02};   // the increment with its translation reversed
  mapping::ExtraPrediction constant_velocity{false, 0.1};   // the previous scan's increment continued
  double max_acceleration_mps2 = 0.0;
  double clearly_off_floor_m = 0.05;  // the match must be off the measured increment by at least this
  template <class V> void visit(V& v) {
    v("reversed_odometry", reversed_odometry);
    v("constant_velocity", constant_velocity);
    v("max_acceleration_mps2", max_acceleration_mps2, options::Range(0.0, 1000.0));
    v("clearly_off_floor_m", clearly_off_floor_m, options::Range(0.0, 1.0));
  }
};

struct RbpfOptions {
  ParticleFilterOptions filter;
  UpdateGateOptions update;
  RbpfExtraPredictionOptions extra_predictions;
  template <class V> void visit(V& v) {
    v("filter", filter);
    v("update", update);
    v("extra_predictions", extra_predictions);
  }
};

struct RbpfStatus {
  int num_particles = 0;
  int num_steps = 0;
  int num_resamples = 0;
  int num_fallbacks = 0;  // particle draws that fell back to the motion model
  int num_matched = 0;    // particle draws from the improved proposal
  int num_tracked = 0;    // of those, matches from the tracked start (proposal.tracked_start)
  int num_matched_between_steps = 0;  // scans between steps placed by a match
  int num_line_refined_between_steps = 0;  // matches of scans (update.refine_lines) refined
  int num_line_refined_draws = 0;          // particle matches (proposal.refine_lines) refined
  int num_reversed_odometry = 0;      // scans whose increment was taken reversed
  int num_constant_velocity = 0;      // scans whose increment was the previous one continued
  double effective_sample_size = 0.0;  // after the last step, before its resampling
  int num_tiles = 0;            // distinct map tiles over all particles (with_map_memory)
  double map_memory_mb = 0.0;   // their cells
};

// GMapping-style SLAM behind the Mapper interface. The best particle (highest accumulated
// weight) gives POSE_MAP, the trajectory and the map; a scan that does not run a filter
// step is placed by odometry from the last step's pose. "Odometry" inside is the measured
// increments as corrected by extra_predictions, chained from the first scan (scans before
// the first odometry message count as standing still).
class RbpfMapper : public mapping::Mapper {
 public:
  explicit RbpfMapper(const RbpfOptions& options);

  void addOdometry(Utime utime, const Pose2& T_odom_base) override;
  mapping::ScanResult addScan(Utime utime, const mapping::RangeData& scan_base) override;
  void finish() override {}

  std::vector<mapping::TrajectoryPoint> trajectory() const override;
  std::optional<Pose2> poseAt(Utime utime) const override;
  mapping::OccupancyGrid occupancyGrid() const override;
  mapping::MapperStatus status() const override;
  // with_map_memory also counts the distinct tiles of all particles (O(particles x tiles)).
  RbpfStatus rbpfStatus(bool with_map_memory = false) const;
  const ParticleFilter& filter() const { return filter_; }

 private:
  struct StepRecord {
    Utime utime;
    Pose2 T_odom_base;
  };
  struct ScanRecord {
    Utime utime;
    int step;           // the last filter step at or before this scan
    Pose2 T_step_base;  // this scan's pose in that step's frame
  };

  std::optional<Pose2> odometryAt(Utime utime) const;
  // The increment since the last scan after extra_predictions; writes the match of the
  // chosen guess against the best particle's map, when one was run.
  Pose2 chooseIncrement(Utime utime, const Pose2& measured, const MatchScan& scan, std::optional<Pose2>* match);
  // Whether an increment over dt_s changes the previous scan's velocity by at most
  // extra_predictions.max_acceleration_mps2 (always, when that is 0).
  bool plausibleVelocityChange(const Pose2& increment, double dt_s) const;
  // The best particle's pose at every step (cached until the next step).
  const std::vector<Pose2>& bestPath() const;

  RbpfOptions options_;
  ParticleFilter filter_;
  ScanMatcher matcher_;
  ScanMatcher refine_matcher_;
  std::vector<std::pair<Utime, Pose2>> odometry_;
  std::vector<StepRecord> steps_;
  std::vector<ScanRecord> scans_;
  int num_dropped_scans_ = 0;
  int num_matched_between_ = 0;
  int num_line_refined_ = 0;
  int num_reversed_ = 0;
  int num_constant_velocity_ = 0;
  int num_fallbacks_ = 0;
  int num_matched_ = 0;
  int num_tracked_ = 0;
  double last_neff_ = 0.0;
  double linear_since_step_ = 0.0;
  double angular_since_step_ = 0.0;
  Pose2 last_scan_odometry_;   // measured
  Pose2 corrected_odometry_;   // chained chosen increments: steps_ and scans_ are in this frame
  Pose2 last_increment_;
  double last_increment_dt_s_ = 0.0;
  double last_match_score_ = -1.0;  // per beam, of the last scan matched in chooseIncrement
  mutable std::vector<Pose2> best_path_;
  mutable int best_path_steps_ = -1;
  mutable int best_path_particle_ = -1;
};

}  // namespace cairn::particle_slam
