#pragma once

// Map quality: what cairn-eval map reports (processes/eval/map_command.cpp).
//
// Of one map, without ground truth (eval/wall_lines.h, eval/wall_pairs.h):
// - walls: lines fitted to its occupied cells; wall_cell_share = cells on walls / occupied.
// - straightness_rms_m: RMS, over every cell on a wall, of its centre's distance to its
//   wall's fitted line (0 for one-cell-thick straight walls, 0.5 cell for two-cell-thick).
// - parallelism: the angle between the fitted lines of opposite walls (corridors, rooms),
//   mean and max over the pairs; 0 for a map whose opposite walls are parallel.
// - blurred_share: cells on doubled walls (either line of a doubled pair, within their
//   overlap) / cells on walls; 0 for a map where every surface was seen once.
// Against a ground-truth map in a known frame (eval/occupancy_match.h):
// - precision, recall, observed recall, F1 of occupied cells at tolerance_m.
// - slope_error: each wall of the map is matched to the ground-truth wall it lies on
//   (parallel within max_angle_deg, its middle within max(tolerance, max_blur_m) of the
//   truth wall's line and inside its extent); the length-weighted RMS and the max of the angle
//   between the two fitted lines. matched_wall_share: the length share of matched walls.

#include <optional>
#include <string>
#include <vector>

#include "core/grid_map.h"
#include "core/pose2.h"
#include "eval/occupancy_match.h"
#include "eval/wall_lines.h"
#include "eval/wall_pairs.h"

namespace cairn::eval {

struct MapQualityOptions {
  double tolerance_cells = 2.0;  // of the coarser map's resolution
  WallOptions walls;
  WallPairOptions pairs;
  bool isValid(std::string* error) const;
};

// Angle statistics (deg) over some items; count 0 when there were none.
struct AngleStats {
  size_t count = 0;
  double mean_deg = 0, rms_deg = 0, max_deg = 0;
};

struct WallQuality {
  size_t occupied_cells = 0;
  size_t walls = 0;
  size_t wall_cells = 0;
  double wall_length_m = 0;
  double straightness_rms_m = 0;  // 0 when there are no walls
  size_t doubled_pairs = 0;
  size_t blurred_cells = 0;
  AngleStats parallelism;  // over opposite pairs
  std::vector<WallPair> doubled;  // where the blur is
  double wallCellShare() const { return occupied_cells ? static_cast<double>(wall_cells) / occupied_cells : 0.0; }
  double blurredShare() const { return wall_cells ? static_cast<double>(blurred_cells) / wall_cells : 0.0; }
};

struct SlopeError {
  AngleStats error;             // over matched walls; rms and mean are length-weighted
  double matched_length_m = 0;  // of the map's walls
  double wall_length_m = 0;
  double matchedShare() const { return wall_length_m > 0 ? matched_length_m / wall_length_m : 0.0; }
};

struct MapQuality {
  WallQuality map;
  std::optional<WallQuality> truth;  // the same metrics of the ground truth: the floor they reach
  std::optional<OccupancyMatch> match;
  std::optional<SlopeError> slope;
};

WallQuality wallQuality(const core::GridMap& map, const std::vector<Wall>& walls, const WallPairOptions& options);

// The walls of `map` (T_truth_map carries them into the truth's frame) against those of the truth.
SlopeError slopeError(const std::vector<Wall>& map_walls, double map_resolution_m, const std::vector<Wall>& truth_walls,
                      const Pose2& T_truth_map, double max_offset_m, const WallPairOptions& options);

// Throws std::invalid_argument when the options are not valid or a map is empty or not a valid grid.
MapQuality evaluateMap(const core::GridMap& map, const core::GridMap* truth, const Pose2& T_truth_map,
                       const MapQualityOptions& options);

}  // namespace cairn::eval
