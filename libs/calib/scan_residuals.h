#pragma once

// Per-beam scan-to-map residuals: every beam endpoint of a scan, placed by the SLAM
// reference pose of that scan, against the map the other scans make at their reference
// poses. The map is the scans' endpoints (thinned per voxel); a beam's residual is its
// distance to the line through the map points around it. Map points from scans close in
// time to the queried one are left out, so the figure measures how well revisits agree,
// not how well a scan agrees with itself.

#include <vector>

#include "calib/windows.h"
#include "core/laser_scan.h"
#include "core/options.h"

namespace cairn::calib {

struct ScanResidualOptions {
  double neighbour_radius_m = 0.15;  // map points within this of the endpoint fit its line
  int min_neighbours = 3;            // fewer: the beam is unmatched
  double voxel_m = 0.03;             // one map point per voxel and time bucket
  double bucket_s = 5.0;             // map points from the query's bucket and the two beside it are left out
  double max_residual_m = 0.3;       // larger residuals are unmatched (outliers), not in the RMS
  int scan_stride = 2;               // every n-th scan of the scored part is queried
  int beam_stride = 2;               // and every n-th beam of it
  template <class V> void visit(V& v) {
    v("neighbour_radius_m", neighbour_radius_m, options::Range(0.01, 2.0));
    v("min_neighbours", min_neighbours, options::Range(2, 100));
    v("voxel_m", voxel_m, options::Range(0.001, 1.0));
    v("bucket_s", bucket_s, options::Range(0.1, 3600.0));
    v("max_residual_m", max_residual_m, options::Range(0.001, 10.0));
    v("scan_stride", scan_stride, options::Range(1, 1000));
    v("beam_stride", beam_stride, options::Range(1, 1000));
  }
};

struct ScanResidualFigures {
  int scans = 0;    // queried scans that have a reference pose
  int beams = 0;    // queried beams with a return
  int matched = 0;  // beams with a map line and a residual below max_residual_m
  int with_neighbours = 0;  // beams with a map line, whatever their residual
  double rms_m = 0.0;
  double mean_abs_m = 0.0;
  double truncated_sum_m2 = 0.0;  // sum over beams with a line of min(residual, max_residual_m)^2
  double matchedFraction() const { return beams > 0 ? static_cast<double>(matched) / beams : 0.0; }
};

// The range a beam really measured, for a reading r: scale * r + bias (identity: 1, 0).
struct RangeModel {
  double scale = 1.0;
  double bias_m = 0.0;
};

// Scans stamped on the same clock as `epoch`; the reference holds one pose per scan SLAM
// placed, at the scan's stamp plus `scan_time_shift_s` (as relativeTimes() gives it).
// Scans with their reference time in [t_from_s, t_to_s] are queried.
ScanResidualFigures scanToMapResiduals(const std::vector<LaserScan>& scans, const std::vector<TimedPose>& reference,
                                       Utime epoch, double scan_time_shift_s, const Pose2& T_base_laser,
                                       const RangeModel& range, double t_from_s, double t_to_s,
                                       const ScanResidualOptions& options);
// The same for several time intervals against one map.
std::vector<ScanResidualFigures> scanToMapResiduals(const std::vector<LaserScan>& scans,
                                                    const std::vector<TimedPose>& reference, Utime epoch,
                                                    double scan_time_shift_s, const Pose2& T_base_laser,
                                                    const RangeModel& range,
                                                    const std::vector<std::pair<double, double>>& intervals,
                                                    const ScanResidualOptions& options);

// The range bias that makes revisits agree best: a line search over |bias| <= max_bias_m
// of the truncated squares of the fitting part's scans (reference time < split_s), scored
// on the rest. The poses stay the reference's.
struct RangeBiasFit {
  bool valid = false;
  double bias_m = 0.0;            // the readings are this much long: RangeModel{1, -bias_m} corrects them
  double stddev_m = 0.0;          // from the curvature of the truncated squares
  double delta_bic = 0.0;         // fitting part, with the bias against without
  double heldout_improvement = 0.0;  // 1 - held-out truncated squares with / without
  ScanResidualFigures heldout_before, heldout_after;
};
RangeBiasFit fitRangeBias(const std::vector<LaserScan>& scans, const std::vector<TimedPose>& reference, Utime epoch,
                          double scan_time_shift_s, const Pose2& T_base_laser, double split_s,
                          const ScanResidualOptions& options, double max_bias_m = 0.2);

}  // namespace cairn::calib
