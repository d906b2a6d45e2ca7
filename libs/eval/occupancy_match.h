#pragma once

// Occupied-cell precision and recall of a map against a ground-truth map, at a distance
// tolerance, after both are put in one frame by a known transform (no alignment is fitted:
// a map that is off is scored as off).
//
// Distances are between cell centres (eval/map_cells.h: a cell's centre is carried into the
// other map's frame and snapped to the cell holding it), so for two maps of one resolution
// on one cell lattice they are exact.

#include <cstddef>

#include "core/grid_map.h"
#include "core/pose2.h"

namespace cairn::eval {

struct OccupancyMatch {
  double tolerance_m = 0;
  size_t map_occupied = 0;            // occupied cells of the evaluated map
  size_t map_matched = 0;             // ... with a ground-truth occupied cell within the tolerance
  size_t truth_occupied = 0;          // occupied cells of the ground truth
  size_t truth_matched = 0;           // ... with an occupied cell of the map within the tolerance
  size_t truth_observed = 0;          // ... with a known (free or occupied) cell of the map within it
  size_t truth_observed_matched = 0;  // ... both
  double mean_error_m = 0;            // mean distance of the matched map cells to the nearest truth cell

  // map_matched / map_occupied: how much of what the map calls a wall is one.
  double precision() const { return ratio(map_matched, map_occupied); }
  // truth_matched / truth_occupied: how much of the world's walls the map has.
  double recall() const { return ratio(truth_matched, truth_occupied); }
  // truth_observed_matched / truth_observed: recall over the part of the world the map
  // covers, so walls the robot never came near do not count against it.
  double observedRecall() const { return ratio(truth_observed_matched, truth_observed); }
  // Harmonic mean of precision and recall.
  double f1() const;

 private:
  static double ratio(size_t a, size_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }
};

// T_truth_map: the pose of the map's frame in the ground truth's frame (identity when both
// are in one frame, as a PGM pair whose YAML origins place them). tolerance_m > 0.
OccupancyMatch matchOccupied(const core::GridMap& map, const core::GridMap& truth, const Pose2& T_truth_map,
                             double tolerance_m);

}  // namespace cairn::eval
