#pragma once

// Effects the odometry residuals cannot see, fitted and judged on the scan-to-map
// residuals (scan_residuals.h) with the poses kept at the reference's: a range bias (a
// wall seen at changing incidence moves by bias * cos(incidence), so revisits disagree)
// and the sweep of a lidar whose scans carry no beam times (a turning or driving sweep is
// bent, by a different amount every scan, so revisits disagree until each scan is
// re-expressed at its mean capture time).
//
// Beams of one scan, and scans close in time, share their errors: significance and the
// standard deviation are taken over time blocks of scans, not beams.

#include <functional>
#include <limits>
#include <vector>

#include "calib/heldout.h"
#include "calib/model.h"
#include "calib/scan_residuals.h"

namespace cairn::calib {

struct ScalarScanFit {
  bool valid = false;
  double value = 0.0;   // the fitted parameter
  double stddev = std::numeric_limits<double>::quiet_NaN();  // sandwich estimate over the fitting part's blocks
  double fit_z = 0.0;   // fitting part: the blocks' mean improvement over the identity in standard errors
  int fit_blocks = 0;
  PairedComparison heldout;  // held-out part, per block
  ScanResidualFigures heldout_before, heldout_after;
};

// The value in [lo, hi] that makes the fitting part's scans (reference time < split_s)
// agree best with the map of all scans; evaluate(value) gives the figures for {fitting
// part, held-out part}. Costs are the truncated squares on the beams that had a map line
// at `identity` (a beam that loses its line counts at the cap), summed per block_s of scan
// time.
ScalarScanFit fitScanScalar(const std::function<std::vector<ScanResidualFigures>(double)>& evaluate, double lo,
                            double hi, double identity, double block_s, double cap_m);

// The base's twist (forward m/s, lateral m/s, yaw rad/s) at each scan's reference time
// (stamp + scan_time_shift_s) as the model predicts it from the wheels, over one scan
// period around it.
std::vector<Eigen::Vector3d> scanTwists(const ModelState& model, const Predictor& predictor,
                                        const std::vector<LaserScan>& scans, Utime epoch, double scan_time_shift_s,
                                        double period_s);

// The median interval between scans (0 with fewer than two).
double scanPeriod(const std::vector<LaserScan>& scans);

}  // namespace cairn::calib
