#pragma once

#include <vector>

#include "core/pose2.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data.h"

namespace cairn::mapping {

// The outcome of a scan match: `found` is false when no pose reached the minimum score.
struct ScanMatchResult {
  bool found = false;
  Pose2 T_grid_node;
  double score = 0.0;
};

// The discrete search of a correlative matcher: rotations of the scan `angular_step_rad`
// apart (chosen so that the farthest point moves at most one cell), and translations of
// up to +-linear_bound cells.
struct SearchWindow {
  int num_angular_steps = 0;  // each side of the initial yaw
  double angular_step_rad = 0.0;
  int linear_bound = 0;
  int numScans() const { return 2 * num_angular_steps + 1; }
  double angleOf(int scan_index) const { return (scan_index - num_angular_steps) * angular_step_rad; }
};

// The angular step moves the farthest point one cell, or, with step_range_m > 0, a point at
// that range (farther points then move up to range / step_range_m cells per step).
SearchWindow makeSearchWindow(double linear_window_m, double angular_window_rad, const PointCloud& points,
                              double resolution_m, double step_range_m = 0.0);

// The scan rotated by each angle of the window and placed at `initial`, as grid cells.
using DiscreteScan = std::vector<Eigen::Array2i>;
std::vector<DiscreteScan> discretizeScans(const ProbabilityGrid& grid, const PointCloud& points_node,
                                          const Pose2& initial_T_grid_node, const SearchWindow& window);

// The pose a discrete candidate stands for.
Pose2 candidatePose(const Pose2& initial_T_grid_node, const SearchWindow& window, int scan_index, int x_offset,
                    int y_offset, double resolution_m);

}  // namespace cairn::mapping
