#pragma once

#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "core/odometry_motion_model.h"
#include "core/options.h"
#include "core/pose2.h"
#include "core/time.h"
#include "mapping/range_data.h"
#include "particle_slam/cow_grid.h"
#include "particle_slam/scan_matcher.h"

namespace cairn::particle_slam {

// Where the improved proposal evaluates the likelihood around a particle's match:
// a (2 n + 1)^3 grid, n = range / step, in x, y and yaw (GMapping's llsamplerange,
// llsamplestep, lasamplerange, lasamplestep).
struct ProposalOptions {
  double linear_range_m = 0.01;
  double linear_step_m = 0.01;
  double angular_range_rad = 0.005;
  double angular_step_rad = 0.005;
  // Not in GMapping: when the mapper tracks the scans between steps, each particle's match
  // also starts from its last step pose moved by the tracked increment (with the particle's
  // own motion-noise draw), and the better-scoring match stands. Over a 1 m / 0.5 rad step the
  // odometry can be off by more than hill climbing recovers (Freiburg 079 at 1001 s: a turn
  // under-reported by 0.3 rad), while the tracked increment is good to a few cm.
  bool tracked_start = true;
  // Not in GMapping (iterations 0: off): each particle's match is refined on point-to-line
  // distances before the Gaussian is fitted around it.
  LineRefinementOptions refine_lines;
  template <class V> void visit(V& v) {
    v("tracked_start", tracked_start);
    v("refine_lines", refine_lines);
    v("linear_range_m", linear_range_m, options::Range(0.0, 1.0));
    v("linear_step_m", linear_step_m, options::Range(1e-4, 1.0));
    v("angular_range_rad", angular_range_rad, options::Range(0.0, 1.0));
    v("angular_step_rad", angular_step_rad, options::Range(1e-4, 1.0));
  }
};

// GMapping's defaults (slam_gmapping's parameter list): 30 particles, resample when
// N_eff < 0.5 N, 0.05 m cells, update after 1 m, 0.5 rad or (off by default) some time.
struct ParticleFilterOptions {
  int num_particles = 30;
  double resample_threshold = 0.5;   // resample when N_eff < threshold * N
  double minimum_score = 0.0;        // below: the match is not trusted, sample the motion model
  double likelihood_gain = 3.0;      // GMapping ogain: weights exp((L - L_max) / (gain * N))
  double resolution_m = 0.05;        // GMapping delta
  double max_usable_range_m = 30.0;  // GMapping maxUrange: longer returns clear space only
  int seed = 1;
  OdometryMotionModelOptions motion_model;
  ScanMatcherOptions scan_matcher;
  ProposalOptions proposal;
  template <class V> void visit(V& v) {
    v("num_particles", num_particles, options::Range(1, 100000));
    v("resample_threshold", resample_threshold, options::Range(0.0, 1.0));
    v("minimum_score", minimum_score, options::AtLeast(0.0));
    v("likelihood_gain", likelihood_gain, options::Range(1e-3, 1e6));
    v("resolution_m", resolution_m, options::Range(0.005, 1.0));
    v("max_usable_range_m", max_usable_range_m, options::Range(0.1, 1000.0));
    v("seed", seed, options::AtLeast(0));
    v("motion_model", motion_model);
    v("scan_matcher", scan_matcher);
    v("proposal", proposal);
  }
};

// One step of a particle's path; parents are shared, so the paths of all particles form
// a tree whose dead branches free themselves.
struct TrajectoryNode {
  TrajectoryNode(int step_in, const Pose2& pose_in, std::shared_ptr<TrajectoryNode> parent_in)
      : step(step_in), pose(pose_in), parent(std::move(parent_in)) {}
  ~TrajectoryNode();  // unlinks iteratively: a long path must not recurse
  TrajectoryNode(const TrajectoryNode&) = delete;
  TrajectoryNode& operator=(const TrajectoryNode&) = delete;
  int step;
  Pose2 pose;
  std::shared_ptr<TrajectoryNode> parent;
};

struct Particle {
  Pose2 pose;       // at the last step
  Pose2 predicted;  // moved by motion-model draws at every scan since the last step
  double log_weight = 0.0;        // since the last resampling
  double total_log_weight = 0.0;  // over the whole run: picks the best particle, as GMapping
  CowGrid map;
  std::shared_ptr<TrajectoryNode> node;
};

struct StepStats {
  bool resampled = false;
  int num_matched = 0;    // particles that took the improved proposal
  int num_fallbacks = 0;  // particles whose match scored at most minimum_score
  int num_tracked = 0;    // particles whose match from the tracked start stood
  double effective_sample_size = 0.0;
  double best_score = 0.0;
};

// A Rao-Blackwellised particle filter (GMapping): each particle carries a pose, a weight,
// a path and its own map. A step draws every particle from the improved proposal: scan
// matching against the particle's own map from its odometry prediction, then sampling
// from a Gaussian fitted to likelihood x motion prior around the match (Grisetti et al.
// 2007), weighted by that product's integral; a match at or below minimum_score falls back
// to the motion model, weighted by the scan likelihood. The scan goes into every map, and
// low-variance resampling runs when N_eff drops below the threshold.
class ParticleFilter {
 public:
  explicit ParticleFilter(const ParticleFilterOptions& options);

  bool initialized() const { return !particles_.empty(); }
  // Puts every particle at `pose` with a map of this scan (one map, shared by all).
  void initialize(const Pose2& pose, const mapping::RangeData& scan_base);
  // Moves every particle's prediction by a motion-model draw for the odometry increment of
  // one scan, as GMapping does at every scan (steps run only on some).
  void predict(const Pose2& odometry_increment, double dt_s);
  // One step with the odometry increment (in the previous step's frame) since the last one;
  // scan matching starts from each particle's prediction, and (proposal.tracked_start) from
  // its last pose moved by tracked_increment when one is given (the motion since the last
  // step that the scans between steps measured, in the same frame).
  StepStats update(const Pose2& odometry_increment, double dt_s, const mapping::RangeData& scan_base,
                   const std::optional<Pose2>& tracked_increment = std::nullopt);

  const std::vector<Particle>& particles() const { return particles_; }
  std::vector<Particle>& mutableParticles() { return particles_; }
  int bestIndex() const;
  int numSteps() const { return num_steps_; }
  int numResamples() const { return num_resamples_; }
  int numLineRefined() const { return num_line_refined_; }  // matches proposal.refine_lines moved
  // Weights as resampling sees them: exp((L - L_max) / (likelihood_gain N)), normalised.
  std::vector<double> normalizedWeights() const;
  const ParticleFilterOptions& options() const { return options_; }

 private:
  // Samples a particle's new pose; returns whether the match was used.
  bool drawParticle(Particle* particle, const Pose2& odometry_increment, double dt_s, const MatchScan& scan,
                    const std::optional<Pose2>& tracked_increment, double* score);
  bool predicted_since_step_ = false;
  int num_tracked_in_step_ = 0;

  ParticleFilterOptions options_;
  OdometryMotionModel motion_;
  ScanMatcher matcher_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  int num_steps_ = 0;
  int num_resamples_ = 0;
  int num_line_refined_ = 0;
};

}  // namespace cairn::particle_slam
