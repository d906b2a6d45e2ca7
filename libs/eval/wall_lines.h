#pragma once

// Walls of an occupancy grid as fitted straight lines, for the map metrics that need no
// ground truth (wall straightness, corridor parallelism, doubled walls) and for the slope of
// a map's walls against the world's.
//
// Extraction: OpenCV's probabilistic Hough transform (cv::HoughLinesP) proposes segments on
// the occupied cells, longest first; each proposal gathers the occupied cells not yet on a
// wall that lie within band_cells of its line (and along it, within max_gap_cells of the
// cells gathered so far), a total-least-squares line is fitted to them (cv::fitLine, L2) and
// the gathering is repeated about the fitted line until it stops changing. The cells are then
// split where consecutive cells along the line are more than max_gap_cells apart; each piece
// at least min_length_m long is a wall, refitted, and its cells leave the pool. Hough runs
// again on what is left until a pass finds no wall.

#include <vector>

#include <Eigen/Core>

#include "core/grid_map.h"

namespace cairn::eval {

struct WallOptions {
  double min_length_m = 0.5;   // shorter runs of cells are clutter, not walls
  double band_cells = 1.0;     // half-width of the strip about a line whose cells are its wall
  double max_gap_cells = 4.0;  // a wider gap along a line (a doorway) ends a wall
  bool isValid(std::string* error) const;
};

struct Wall {
  Eigen::Vector2d centroid;               // of its cells, in the map frame (m); on the fitted line
  Eigen::Vector2d direction;              // unit; angle in [0, 180) deg
  double t_min_m = 0, t_max_m = 0;        // extent of its cell centres along direction, from centroid
  std::vector<Eigen::Vector2d> cells;     // centres of its occupied cells (m)
  double rms_m = 0;                       // RMS distance of its cell centres to the fitted line

  // From the first to the last cell centre, plus one cell.
  double length(double resolution_m) const { return t_max_m - t_min_m + resolution_m; }
  double angleRad() const;  // in [0, pi)
  Eigen::Vector2d normal() const { return {-direction.y(), direction.x()}; }
  Eigen::Vector2d at(double t_m) const { return centroid + t_m * direction; }
  double along(const Eigen::Vector2d& p) const { return direction.dot(p - centroid); }
  double offset(const Eigen::Vector2d& p) const { return normal().dot(p - centroid); }  // signed, m
};

// The walls of `map`'s occupied cells (eval/map_cells.h), in a deterministic order.
std::vector<Wall> extractWalls(const core::GridMap& map, const WallOptions& options);

// The smallest angle between two lines' directions, in [0, pi/2].
double angleBetweenRad(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

}  // namespace cairn::eval
