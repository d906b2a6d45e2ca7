#pragma once

// Neighbouring parallel walls, for two map metrics without ground truth:
//
// - A doubled (blurred) wall: one surface seen twice from poses that disagree, so the map
//   holds two parallel lines a little apart. Two walls are a doubled wall when they are
//   parallel (within max_angle_deg), overlap along at least min_overlap of the shorter,
//   are neighbours (no third parallel wall between them over the overlap), lie between
//   min_blur_cells cells and max_blur_m apart, and the sensor saw between them: at at least
//   half the stations along the overlap (one per cell) a cell strictly between the lines is
//   free. The two faces of a real thick wall have unknown cells between them (no beam gets
//   inside a wall), and lines closer than min_blur_cells are one wall as thick as the grid
//   and a sensor's noise make it.
// - Opposite walls (a corridor or a room): parallel (within max_angle_deg) neighbours
//   overlapping as above, more than max_blur_m and at most max_opposite_m apart, with free
//   cells halfway between them at at least half the stations. Their parallelism is the
//   angle between their fitted lines.
//
// Separation: the distance between the lines at the middle of the overlap, measured along
// the first wall's normal.

#include <string>
#include <vector>

#include "core/grid_map.h"
#include "eval/wall_lines.h"

namespace cairn::eval {

struct WallPairOptions {
  double max_angle_deg = 10.0;
  double min_overlap = 0.5;  // of the shorter wall's length
  double min_blur_cells = 2.0;
  double max_blur_m = 0.3;
  double max_opposite_m = 10.0;
  bool isValid(std::string* error) const;
};

enum class PairKind { kDoubled, kOpposite };

struct WallPair {
  PairKind kind;
  int first = 0, second = 0;  // indices into the walls
  double separation_m = 0;
  double angle_deg = 0;       // between the fitted lines
  double overlap_m = 0;
  Eigen::Vector2d middle;     // of the overlap, halfway between the lines (map frame)
  double seen_between = 0;    // share of stations with a free cell between the lines
};

// Every doubled and opposite pair of `walls` (extracted from `map`), in index order.
std::vector<WallPair> findWallPairs(const core::GridMap& map, const std::vector<Wall>& walls,
                                    const WallPairOptions& options);

}  // namespace cairn::eval
