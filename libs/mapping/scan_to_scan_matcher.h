#pragma once

#include <optional>

#include "core/options.h"
#include "core/pose2.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

// Point-to-line ICP of a node's scan against the previous node's scan. Local SLAM places
// each scan against a 5 cm probability grid; two raw scans a few tenths of a second apart
// fix their relative rotation more precisely (on the Kuemmerle logs' short relations,
// 0.29-0.36 deg against local SLAM's 0.35-0.38 deg). The pose graph adds this relative pose
// as a second constraint between consecutive nodes, beside local SLAM's
// (pose_graph.scan_to_scan_*_weight; by default its rotation only).
struct ScanToScanMatcherOptions {
  bool enabled = true;
  // Correspondences farther than this are ignored; the distance halves at each stage
  // (after convergence or `iterations_per_stage`) down to the minimum.
  double max_correspondence_distance_m = 0.3;
  double min_correspondence_distance_m = 0.08;
  int iterations_per_stage = 15;
  double huber_m = 0.02;  // point-to-line distances beyond this weigh less (Huber)
  // Neighbouring beams farther apart than this do not define a line (an edge or a gap).
  double max_neighbour_gap_m = 0.15;
  // Pull toward local SLAM's relative translation, per unit of the mean point-to-line
  // cost: along a corridor the lines do not fix the step and local SLAM's stays.
  double translation_prior_weight = 0.02;
  double min_matched_fraction = 0.3;  // of the scan's points, or local SLAM's relative pose stays
  // A match further than this from local SLAM's relative pose is not trusted either.
  double max_correction_m = 0.1;
  double max_correction_deg = 2.0;
  template <class V> void visit(V& v) {
    v("enabled", enabled);
    v("max_correspondence_distance_m", max_correspondence_distance_m, options::Range(0.01, 5.0));
    v("min_correspondence_distance_m", min_correspondence_distance_m, options::Range(0.01, 5.0));
    v("iterations_per_stage", iterations_per_stage, options::Range(1, 1000));
    v("huber_m", huber_m, options::Range(0.001, 1.0));
    v("max_neighbour_gap_m", max_neighbour_gap_m, options::Range(0.001, 5.0));
    v("translation_prior_weight", translation_prior_weight, options::AtLeast(0.0));
    v("min_matched_fraction", min_matched_fraction, options::Range(0.0, 1.0));
    v("max_correction_m", max_correction_m, options::AtLeast(0.0));
    v("max_correction_deg", max_correction_deg, options::Range(0.0, 180.0));
  }
  bool isValid(std::string* error) const {
    if (min_correspondence_distance_m <= max_correspondence_distance_m) return true;
    *error = "min_correspondence_distance_m must not exceed max_correspondence_distance_m";
    return false;
  }
};

// A node's scan as the reference of the next node's match: its local pose and its returns
// (base frame, beam order).
struct NodeScan {
  Pose2 T_local_node;
  PointCloud returns;
};

struct ScanToScanMatch {
  Pose2 T_reference_scan;  // the scan's pose in the reference scan's frame
  int matched = 0;         // points with a correspondence at the last iteration
};

class ScanToScanMatcher {
 public:
  explicit ScanToScanMatcher(const ScanToScanMatcherOptions& options) : options_(options) {}

  // `reference` and `scan` are returns in beam order (neighbours define the lines), each in
  // its own frame; `initial_T_reference_scan` is where to start. Empty when the match is
  // not trusted (too few correspondences, or too far from the start).
  std::optional<ScanToScanMatch> match(const PointCloud& reference, const PointCloud& scan,
                                       const Pose2& initial_T_reference_scan) const;

 private:
  ScanToScanMatcherOptions options_;
};

}  // namespace cairn::mapping
