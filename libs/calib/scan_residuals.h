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

// One queried scan's share of the figures, for paired comparisons by time block.
struct ScanCost {
  double t_s = 0.0;
  double truncated_sum_m2 = 0.0;
  int with_neighbours = 0;
};

struct ScanResidualFigures {
  int scans = 0;    // queried scans that have a reference pose
  int beams = 0;    // queried beams with a return
  int matched = 0;  // beams with a map line and a residual below max_residual_m
  int with_neighbours = 0;  // beams with a map line, whatever their residual
  double rms_m = 0.0;
  double mean_abs_m = 0.0;
  double truncated_sum_m2 = 0.0;  // sum over beams with a line of min(residual, max_residual_m)^2
  std::vector<ScanCost> per_scan;  // every queried scan
  double matchedFraction() const { return beams > 0 ? static_cast<double>(matched) / beams : 0.0; }
};

// How the scans are read. The range a beam really measured, for a reading r: scale * r +
// bias (identity: 1, 0). A scan without beam times whose beams were captured one after
// another over sweep_s (first to last beam; negative: last to first) is re-expressed at
// its mean capture time with the base's motion during the sweep (a constant twist per
// scan, given with the scans).
struct ScanModel {
  double scale = 1.0;
  double bias_m = 0.0;
  double sweep_s = 0.0;
};

// Scans stamped on the same clock as `epoch`; the reference holds one pose per scan SLAM
// placed, at the scan's stamp plus `scan_time_shift_s` (as relativeTimes() gives it).
// Scans with their reference time in [t_from_s, t_to_s] are queried. `twists` (one per
// scan: forward m/s, lateral m/s, yaw rad/s of the base) is needed for a sweep.
ScanResidualFigures scanToMapResiduals(const std::vector<LaserScan>& scans, const std::vector<TimedPose>& reference,
                                       Utime epoch, double scan_time_shift_s, const Pose2& T_base_laser,
                                       const ScanModel& model, double t_from_s, double t_to_s,
                                       const ScanResidualOptions& options,
                                       const std::vector<Eigen::Vector3d>* twists = nullptr);
// The same for several time intervals against one map.
std::vector<ScanResidualFigures> scanToMapResiduals(const std::vector<LaserScan>& scans,
                                                    const std::vector<TimedPose>& reference, Utime epoch,
                                                    double scan_time_shift_s, const Pose2& T_base_laser,
                                                    const ScanModel& model,
                                                    const std::vector<std::pair<double, double>>& intervals,
                                                    const ScanResidualOptions& options,
                                                    const std::vector<Eigen::Vector3d>* twists = nullptr);

}  // namespace cairn::calib
