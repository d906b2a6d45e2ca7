#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/options.h"
#include "core/pose2.h"
#include "mapping/range_data.h"
#include "particle_slam/cow_grid.h"

namespace cairn::particle_slam {

// GMapping's beam endpoint matcher. For each beam end point the cells
// within +-kernel_size of its cell are searched for an occupied cell (hits/visits above
// fullness_threshold) whose neighbour one cell back along the beam is not occupied; d is
// the distance from the end point to that cell's mean hit point.
//   score      = sum over beams that found one of exp(-d^2 / sigma)     (GMapping's units:
//                at most the number of beams used, so minimum_score reads the same)
//   likelihood = sum over beams of -d^2 / likelihood_sigma, or null_likelihood / likelihood_sigma
//                for a beam that found none.
// Defaults are GMapping's. sigma 0.05 leaves the score nearly flat within a cell, so hill
// climbing stops a few cm from the optimum, differently for each start: on Intel that
// spread is what keeps 30 particles diverse enough to close loops (0.067 m relation error
// against 0.46 m with sigma 0.01, which matches single scans to within a few mm).
// Refining each particle's match on point-to-line distances afterwards (LineRefinementOptions)
// does not lose that diversity: the climbs from different starts end on different sides of
// the flat optimum, and the refinement only moves each to the nearby sub-cell optimum of its
// own map (Intel 30 particles: 0.028 m mean over seeds 1-3 with it, 0.053 without).
// The score is GMapping's (a beam within 5 cm of its cell's mean hit point scores >= 0.95),
// so minimum_score reads as in GMapping: about that many well-matched beams.
struct ScanMatcherOptions {
  double sigma = 0.05;             // m^2 (GMapping sigma)
  int kernel_size = 1;             // cells (GMapping kernelSize)
  double likelihood_sigma = 0.075;  // m^2 (GMapping lsigma)
  double null_likelihood = -0.5;   // GMapping's nullLikelihood
  double fullness_threshold = 0.1;
  double linear_step_m = 0.05;     // first hill-climbing steps (GMapping lstep, astep)
  double angular_step_rad = 0.05;
  int refinements = 5;             // step halvings (GMapping iterations)
  int beam_skip = 0;               // use every (beam_skip + 1)-th beam (GMapping lskip)
  template <class V> void visit(V& v) {
    v("sigma", sigma, options::Range(1e-6, 10.0));
    v("kernel_size", kernel_size, options::Range(0, 10));
    v("likelihood_sigma", likelihood_sigma, options::Range(1e-6, 10.0));
    v("null_likelihood", null_likelihood, options::Range(-100.0, 0.0));
    v("fullness_threshold", fullness_threshold, options::Range(0.0, 1.0));
    v("linear_step_m", linear_step_m, options::Range(1e-4, 1.0));
    v("angular_step_rad", angular_step_rad, options::Range(1e-4, 1.0));
    v("refinements", refinements, options::Range(0, 20));
    v("beam_skip", beam_skip, options::Range(0, 100));
  }
};

// Sub-cell refinement of a match (not in GMapping): Gauss-Newton on point-to-line
// distances. Each beam end is associated with its nearest occupied cell mean (as the score
// does, within +-kernel_size), a line is fitted to the occupied cell means within
// +-neighbourhood_cells of that cell, and the pose minimises the Huber-weighted distances of
// the end points to their lines. Hill climbing on GMapping's score stops where a step no
// longer improves a sum of per-beam Gaussians of the distance to the nearest cell mean,
// which along a wall jumps from mean to mean 5 cm apart; the distance to the fitted line
// is smooth across cells. iterations 0: off.
struct LineRefinementOptions {
  int iterations = 0;               // Gauss-Newton steps (each re-associates the beams)
  int neighbourhood_cells = 2;      // line fit over the occupied means in (2 n + 1)^2 cells
  double huber_m = 0.02;            // residuals beyond this are down-weighted (Huber)
  double max_residual_m = 0.1;      // beams farther than this from their line are left out
  double max_shift_m = 0.1;         // a result farther from the start than this is not taken
  double max_rotation_rad = 0.05;   // nor one turned by more than this
  int min_beams = 20;               // fewer beams on lines: not taken
  template <class V> void visit(V& v) {
    v("iterations", iterations, options::Range(0, 100));
    v("neighbourhood_cells", neighbourhood_cells, options::Range(1, 5));
    v("huber_m", huber_m, options::Range(1e-4, 1.0));
    v("max_residual_m", max_residual_m, options::Range(1e-3, 1.0));
    v("max_shift_m", max_shift_m, options::Range(0.0, 10.0));
    v("max_rotation_rad", max_rotation_rad, options::Range(0.0, 3.2));
    v("min_beams", min_beams, options::Range(3, 100000));
  }
};

// The beams a matcher uses, in the base frame: end points, and points one cell short of
// them along the beam.
struct MatchScan {
  std::vector<Eigen::Vector2d> ends;
  std::vector<Eigen::Vector2d> frees;
  bool empty() const { return ends.empty(); }
};
// Returns within max_usable_range_m of the sensor origin, every (beam_skip + 1)-th.
MatchScan makeMatchScan(const mapping::RangeData& scan_base, double max_usable_range_m, int beam_skip,
                        double resolution_m);

struct ScoreAndLikelihood {
  double score = 0.0;
  double log_likelihood = 0.0;
  int num_matched = 0;
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options) : options_(options) {}

  double score(const CowGrid& grid, const Pose2& T_grid_base, const MatchScan& scan) const;
  ScoreAndLikelihood scoreAndLikelihood(const CowGrid& grid, const Pose2& T_grid_base, const MatchScan& scan) const;
  // GMapping's optimize(): hill climbing in x, y and yaw from `initial`, halving the steps
  // `refinements` times; returns the best score and writes its pose.
  double optimize(const CowGrid& grid, const Pose2& initial, const MatchScan& scan, Pose2* best) const;
  // LineRefinementOptions: writes the refined pose and returns true, or leaves *refined at
  // `initial` and returns false when the refinement is off, too few beams lie on lines or
  // the result moved beyond max_shift_m / max_rotation_rad.
  bool refineToLines(const CowGrid& grid, const Pose2& initial, const MatchScan& scan,
                     const LineRefinementOptions& options, Pose2* refined) const;

 private:
  template <bool kLikelihood>
  ScoreAndLikelihood evaluate(const CowGrid& grid, const Pose2& T_grid_base, const MatchScan& scan) const;
  ScanMatcherOptions options_;
};

}  // namespace cairn::particle_slam
