#pragma once

// LIO-SAM-style preprocessing of one 2D lidar sweep, one function per step, each with
// its own options. Steps that reject a beam set its range to NaN, so beam indices (and
// neighbours) stay those of the sensor. The filters return how many beams they removed;
// removeInvalidBeams returns how many beams are without a return after it (NaN input included).
//
//   removeInvalidBeams -> removeIsolatedBeams -> removeOccludedBeams -> removeParallelBeams -> deskewScan
//   -> computeCurvature -> extractFeatures (per-sector corners, flat points) -> voxelFilter

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/laser_scan.h"
#include "core/options.h"
#include "core/pose2.h"
#include "core/time.h"

namespace cairn::sensors {

// Inf, NaN and ranges outside [max(scan min, min_range_m), min(scan max, max_range_m)].
// Beams beyond the upper limit (or +inf) become +inf, "no return" that still tells a
// mapper the beam's direction is free; the others (NaN, negative, too near) become NaN.
struct RangeFilterOptions {
  double min_range_m = 0.1;
  double max_range_m = 100.0;
  template <class V> void visit(V& v) {
    v("min_range_m", min_range_m, options::Range(0.0, 1000.0));
    v("max_range_m", max_range_m, options::Range(0.0, 1000.0));
  }
};
int removeInvalidBeams(LaserScan* scan, const RangeFilterOptions& options);

// Returns with no surface around them: sunlight, dust, a spray of spurious short ranges.
// A beam is kept when min_neighbours valid beams within `window` beams of it have their point within
// max(gap_m, gap_ratio * r * dtheta) of its own (r its range, dtheta the angle between the
// two beams): a surface seen at an incidence above asin(1 / gap_ratio) gives such
// neighbours (10 degrees at 6, the parallel filter's default). With min_neighbours 2 an
// object needs three beams to stay (a post of 0.15 m at 5 m under an RPLIDAR's 0.9 degrees);
// two independent spurious returns rarely support each other twice. Runs before the occlusion filter, so a spurious near
// return does not hide the wall beside it.
struct IsolatedBeamFilterOptions {
  bool enabled = false;
  int window = 2;
  int min_neighbours = 2;
  double gap_m = 0.05;
  double gap_ratio = 6.0;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("window", window, options::Range(1, 50));
    v("min_neighbours", min_neighbours, options::Range(1, 100));
    v("gap_m", gap_m, options::Range(0.0, 10.0));
    v("gap_ratio", gap_ratio, options::Range(1.0, 100.0));
  }
};
int removeIsolatedBeams(LaserScan* scan, const IsolatedBeamFilterOptions& options);

// Where two neighbouring valid beams differ by more than depth_jump_m and more than
// depth_jump_ratio of the nearer range, the far side is (partly) hidden behind the near
// edge: the far beam and neighbours-1 more beams beyond it go. The ratio keeps a wall seen
// at a shallow angle (whose range grows by r * cot(incidence) per radian) from counting.
struct OcclusionFilterOptions {
  bool enabled = true;
  double depth_jump_m = 0.3;
  double depth_jump_ratio = 0.1;
  int neighbours = 3;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("depth_jump_m", depth_jump_m, options::Range(0.001, 100.0));
    v("depth_jump_ratio", depth_jump_ratio, options::Range(0.0, 10.0));
    v("neighbours", neighbours, options::Range(1, 100));
  }
};
int removeOccludedBeams(LaserScan* scan, const OcclusionFilterOptions& options);

// Beams that meet the surface (the line through their two neighbours' points, or through
// the one valid neighbour and the beam's own point) at less than min_incidence_deg: their range is unreliable and their points are sparse.
struct ParallelBeamFilterOptions {
  bool enabled = true;
  double min_incidence_deg = 10.0;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("min_incidence_deg", min_incidence_deg, options::Range(0.0, 90.0));
  }
};
int removeParallelBeams(LaserScan* scan, const ParallelBeamFilterOptions& options);

// Stamped poses T_odom_base (wheel odometry), interpolated on SE(2).
class PoseSource {
 public:
  // Out-of-order stamps (not after the last) are ignored and counted.
  void add(Utime utime, const Pose2& T_odom_base);
  // Interpolates between samples; beyond the newest sample extrapolates at the last
  // velocity by up to max_extrapolation_s. False when the stamp is not covered.
  bool poseAt(Utime utime, double max_extrapolation_s, Pose2* T_odom_base) const;
  // Drops samples older than utime, keeping one before it.
  void trimBefore(Utime utime);
  bool empty() const { return samples_.empty(); }
  Utime newest() const { return samples_.empty() ? 0 : samples_.back().first; }
  int64_t rejected() const { return rejected_; }

 private:
  std::vector<std::pair<Utime, Pose2>> samples_;
  int64_t rejected_ = 0;
};

// Moves every beam to the laser pose at the scan stamp (time offset 0): the point seen
// at utime + time_offset_s[i] is re-expressed in the laser frame at utime, and the beam's
// range and angle become that point's. Time offsets are then zero.
struct DeskewOptions {
  bool enabled = true;
  double max_extrapolation_s = 0.05;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("max_extrapolation_s", max_extrapolation_s, options::Range(0.0, 1.0));
  }
};
enum class DeskewResult { kDone, kDisabled, kNoPose };
DeskewResult deskewScan(LaserScan* scan, const PoseSource& poses, const Pose2& T_base_laser,
                        const DeskewOptions& options);

// Curvature of each beam's point from its `half_window` neighbours on both sides (all
// must be valid): |sum_j (p_j - p_i)| / sum_j |p_j - p_i|, 0 on a straight line, about
// 0.7 at a right-angle corner, 1 at the end of a line. NaN where it is undefined.
struct CurvatureOptions {
  int half_window = 3;
  template <class V> void visit(V& v) { v("half_window", half_window, options::Range(1, 50)); }
};
std::vector<float> computeCurvature(const LaserScan& scan, const CurvatureOptions& options);

struct FeaturePoint {
  Eigen::Vector2d p_base;
  float curvature = 0.0f;
  int beam = -1;  // index in the scan (-1 after voxel averaging of several)
};

struct ScanFeatures {
  std::vector<FeaturePoint> corners;
  std::vector<FeaturePoint> flats;
};

// The valid beams are cut into `sectors` equal runs; in each the highest-curvature
// beams above corner_threshold become corners (at most max_corners_per_sector, with no
// other corner within suppression_beams), and beams below flat_threshold are flat
// points (at most max_flat_per_sector, 0 = all). Points are returned in the base frame.
struct FeatureOptions {
  int sectors = 6;
  int max_corners_per_sector = 20;
  int max_flat_per_sector = 0;
  double corner_threshold = 0.25;
  double flat_threshold = 0.05;
  int suppression_beams = 3;
  template <class V> void visit(V& v) {
    v("sectors", sectors, options::Range(1, 360));
    v("max_corners_per_sector", max_corners_per_sector, options::Range(0, 100000));
    v("max_flat_per_sector", max_flat_per_sector, options::Range(0, 100000));
    v("corner_threshold", corner_threshold, options::Range(0.0, 1.0));
    v("flat_threshold", flat_threshold, options::Range(0.0, 1.0));
    v("suppression_beams", suppression_beams, options::Range(0, 100));
  }
};
ScanFeatures extractFeatures(const LaserScan& scan, const std::vector<float>& curvature, const Pose2& T_base_laser,
                             const FeatureOptions& options);

// Averages the points (and curvatures) falling in each leaf_size_m square; output in
// cell order, so it does not depend on the input order.
struct VoxelFilterOptions {
  bool enabled = false;
  double leaf_size_m = 0.1;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("leaf_size_m", leaf_size_m, options::Range(0.001, 100.0));
  }
};
std::vector<FeaturePoint> voxelFilter(const std::vector<FeaturePoint>& points, const VoxelFilterOptions& options);

// All steps, in order; the voxel filter applies to the flat points.
struct ScanPreprocessingOptions {
  RangeFilterOptions range;
  IsolatedBeamFilterOptions isolated;
  OcclusionFilterOptions occlusion;
  ParallelBeamFilterOptions parallel;
  DeskewOptions deskew;
  CurvatureOptions curvature;
  FeatureOptions features;
  VoxelFilterOptions voxel;
  template <class V> void visit(V& v) {
    v("range", range);
    v("isolated", isolated);
    v("occlusion", occlusion);
    v("parallel", parallel);
    v("deskew", deskew);
    v("curvature", curvature);
    v("features", features);
    v("voxel", voxel);
  }
};

struct PreprocessingCounts {
  int invalid = 0;
  int isolated = 0;
  int occluded = 0;
  int parallel = 0;
  DeskewResult deskew = DeskewResult::kDisabled;
};

// Runs every step on `scan` (filtered and de-skewed in place) and returns the features.
ScanFeatures preprocessScan(LaserScan* scan, const PoseSource& poses, const Pose2& T_base_laser,
                            const ScanPreprocessingOptions& options, PreprocessingCounts* counts);

}  // namespace cairn::sensors
