#pragma once

// The sweep of a lidar whose scans carry no beam times, profiled with SLAM in the loop.
//
// Fitted at the poses of SLAM on the bent scans (scan_effects.h), most of a sweep is not
// seen: each pose already absorbs part of its scan's bend (on the campaign's tuning logs
// 30-65 % of the sweep is seen on a 360-degree 12 m lidar, 0-27 % on a 240-degree 4 m one).
// Here every trial sweep gets SLAM of its own, on scans de-swept by it, and the scans read
// with that sweep are scored at those poses against the map they make: the profile of the
// scan-to-map cost over the poses. A trial is compared with the run at no sweep scan by
// scan (matched by capture time), summed per block of scan time as fitScanScalar does, and
// the blocks compared by the log of their cost ratio.
//
// The trial values follow a fixed schedule (SLAM runs are the cost: 7 to 9 of them):
// the baselines 0 and +-period/20; +-period/2; on the better side, period/4 and period; then,
// twice at most, the vertex of the parabola through the best value and its neighbours when it
// is not one of them (or 3/4 period when the best is the search bound, period). The best
// trial is judged against each baseline, and the weakest comparison counts: SLAM's outcome
// depends chaotically on its input, and one run at no sweep can stray where others do not.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calib/scan_residuals.h"

namespace cairn::calib {

// One trial's scans (fitting and held-out part) keyed by capture time in ms on the log's
// clock (reference time, epoch included), so that runs with different epochs line up.
struct SweepTrial {
  double sweep_s = 0.0;
  std::map<long long, ScanCost> fit, heldout;
  double fit_cost = 0.0, heldout_cost = 0.0;  // block sums against the run at no sweep (set by the profile)
  double fit_score = 0.0;  // the fitting blocks' mean log(cost at no sweep / cost here): higher is better
};
// figures: {fitting part, held-out part} as scanToMapResiduals gives them for the run's
// reference, whose times are relative to `epoch`.
SweepTrial sweepTrial(double sweep_s, const std::vector<ScanResidualFigures>& figures, Utime epoch);

// Blocks compared by the log of their cost ratio, without / with: their mean in standard
// errors (t), and the fall of the blocks' geometric mean cost (improvement, 1 - exp(-mean)).
struct PairedRatios {
  int blocks = 0;
  double improvement = 0.0;
  double t = 0.0;
};
PairedRatios pairedRatios(const std::vector<double>& log_ratios);

struct ProfiledSweep {
  bool valid = false;
  double value = 0.0;
  // Sandwich over the fitting part's blocks on the parabola around the value, at least half
  // the distance to the nearest other trial; NaN: none (the cost not convex there).
  double stddev = 0.0;
  double fit_z = 0.0;   // fitting part: the blocks' log cost ratio to no sweep, in standard errors
  int fit_blocks = 0;
  PairedRatios heldout;  // held-out part, per block
};

class SweepProfile {
 public:
  // `period_s`: the scans' period (the sweep is searched in [-period, period]).
  SweepProfile(double period_s, double block_s, double cap_m);
  // The next sweep to run SLAM with, or none: the profile is complete.
  std::optional<double> next() const;
  void add(SweepTrial trial);
  ProfiledSweep result() const;
  const std::vector<SweepTrial>& trials() const { return trials_; }
  // A trial's cost per block of scan time (index: seconds on the log's clock / block_s),
  // on the scans the run at no sweep placed too, its beams that lost their map line there
  // counted at the cap.
  std::map<long, double> blocks(const SweepTrial& trial, bool heldout) const;

 private:
  std::vector<double> logRatios(const SweepTrial& trial, bool heldout, const SweepTrial& baseline) const;
  const SweepTrial* at(double sweep_s) const;
  // The vertex of the parabola through the best trial on the chosen side and its
  // neighbours (the best value itself when the cost is not convex there).
  double vertex() const;
  double period_s_, block_s_, cap2_;
  std::vector<SweepTrial> trials_;
  bool vertex_tried_ = false;
};

}  // namespace cairn::calib
