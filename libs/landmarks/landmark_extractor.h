#pragma once

// Point landmarks (poles, tree trunks, reflectors) from one lidar sweep: runs of consecutive
// returns that lie close together, are small, and stand in front of what is behind them on
// both sides (a free-standing object, not the end of a wall). Each becomes a range-bearing
// observation of the object's centre: the bearing of the middle of its silhouette, and the
// mean range of its returns plus pi/8 of its diameter (the mean depth of a circle's visible
// half below its front point, for returns spread evenly in bearing).

#include <string>

#include "core/laser_scan.h"
#include "core/options.h"
#include "landmarks/landmark_observation.h"

namespace cairn::landmarks {

struct LandmarkExtractorOptions {
  double min_range_m = 0.3;
  double max_range_m = 30.0;        // landmarks are looked for within this range
  double cluster_gap_m = 0.2;       // consecutive returns closer than this belong to one object
  double min_diameter_m = 0.0;
  double max_diameter_m = 0.6;      // larger clusters are walls, cars, hedges
  int min_points = 1;
  double depth_jump_m = 0.5;        // both neighbouring beams lie this much further, or see nothing
  double min_intensity = 0.0;       // > 0: reflectors only (the brightest return of the cluster reaches it)
  double range_sigma_m = 0.05;      // of the centre estimate, reported with every observation
  double bearing_sigma_rad = 0.01;
  options::XyYaw mount_xyyaw{0.0, 0.0, 0.0};  // T_base_sensor
  template <class V> void visit(V& v) {
    v("min_range_m", min_range_m, options::Range(0.0, 1000.0));
    v("max_range_m", max_range_m, options::Range(0.01, 1000.0));
    v("cluster_gap_m", cluster_gap_m, options::Range(1e-3, 10.0));
    v("min_diameter_m", min_diameter_m, options::Range(0.0, 100.0));
    v("max_diameter_m", max_diameter_m, options::Range(1e-3, 100.0));
    v("min_points", min_points, options::Range(1, 10000));
    v("depth_jump_m", depth_jump_m, options::Range(0.0, 100.0));
    v("min_intensity", min_intensity, options::AtLeast(0.0));
    v("range_sigma_m", range_sigma_m, options::Range(1e-4, 10.0));
    v("bearing_sigma_rad", bearing_sigma_rad, options::Range(1e-5, 1.0));
    v("mount_xyyaw", mount_xyyaw);
  }
  bool isValid(std::string* error) const;
};

struct ExtractorCounts {
  int clusters = 0;
  int too_small = 0;     // fewer points or a smaller diameter than asked
  int too_large = 0;
  int not_free = 0;      // a neighbour at the same depth, or at the edge of the sweep
  int too_dim = 0;
};

// Throws std::invalid_argument when the options are not valid.
LandmarkScan extractLandmarks(const LaserScan& scan, const LandmarkExtractorOptions& options,
                              ExtractorCounts* counts = nullptr);

}  // namespace cairn::landmarks
