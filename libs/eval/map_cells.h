#pragma once

// What a map's cells say, for the map metrics: map_server's thresholds on 0..100
// occupancy (occupied_thresh 0.65, free_thresh 0.196), so a trinary map (-1, 0, 100), a
// map read from PGM+YAML and a 0..100 grid are read alike.

#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/grid_map.h"

namespace cairn::eval {

inline bool isOccupiedCell(int8_t cell) { return cell >= 65; }
inline bool isFreeCell(int8_t cell) { return cell >= 0 && cell <= 19; }
inline bool isKnownCell(int8_t cell) { return cell >= 0; }

// The cells of `map` that satisfy `pred`, as an 8-bit image (255 where it holds), row y of
// the image being row y of the grid (the grid's bottom row first; no flip, so angles in the
// image are angles in the map frame).
template <class Pred> cv::Mat1b cellMask(const core::GridMap& map, const Pred& pred) {
  cv::Mat1b mask(map.height, map.width, uint8_t{0});
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) mask(y, x) = pred(map.at(x, y)) ? 255 : 0;
  }
  return mask;
}

// The distance (m) from any point to the nearest cell of a set, by cell centres: the point
// is snapped to the grid cell holding it, and the exact Euclidean distance between that
// cell's centre and the nearest set cell's centre is returned (OpenCV's precise distance
// transform). Points farther than `reach_m` outside the grid, and every point when the set
// is empty, are infinitely far.
class CellDistanceField {
 public:
  CellDistanceField(const core::GridMap& map, const cv::Mat1b& set, double reach_m);
  double distanceM(const Eigen::Vector2d& p) const;

 private:
  double resolution_m_, origin_x_m_, origin_y_m_;
  int pad_ = 0;
  bool empty_ = true;
  cv::Mat1f distance_cells_;
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace cairn::eval
