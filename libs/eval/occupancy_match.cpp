#include "eval/occupancy_match.h"

#include "eval/map_cells.h"

namespace cairn::eval {
namespace {

// Calls visit(centre in the other frame) for every cell of `map` that satisfies pred.
template <class Pred, class Visit>
void forEachCell(const core::GridMap& map, const Pose2& T_other_map, const Pred& pred, const Visit& visit) {
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (pred(map.at(x, y))) visit(T_other_map * map.cellCenter(x, y));
    }
  }
}

}  // namespace

double OccupancyMatch::f1() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

OccupancyMatch matchOccupied(const core::GridMap& map, const core::GridMap& truth, const Pose2& T_truth_map,
                             double tolerance_m) {
  OccupancyMatch m;
  m.tolerance_m = tolerance_m;
  // A hair over the tolerance, so that a neighbour exactly `tolerance` away counts however
  // the cell centres round.
  const double within = tolerance_m * (1 + 1e-9);
  const CellDistanceField to_truth(truth, cellMask(truth, isOccupiedCell), tolerance_m);
  double error_sum = 0;
  forEachCell(map, T_truth_map, isOccupiedCell, [&](const Eigen::Vector2d& p) {
    ++m.map_occupied;
    const double d = to_truth.distanceM(p);
    if (d > within) return;
    ++m.map_matched;
    error_sum += d;
  });
  if (m.map_matched > 0) m.mean_error_m = error_sum / static_cast<double>(m.map_matched);

  const CellDistanceField to_map_wall(map, cellMask(map, isOccupiedCell), tolerance_m);
  const CellDistanceField to_map_known(map, cellMask(map, isKnownCell), tolerance_m);
  forEachCell(truth, T_truth_map.inverse(), isOccupiedCell, [&](const Eigen::Vector2d& p) {
    ++m.truth_occupied;
    const bool matched = to_map_wall.distanceM(p) <= within;
    m.truth_matched += matched;
    if (to_map_known.distanceM(p) <= within) {
      ++m.truth_observed;
      m.truth_observed_matched += matched;
    }
  });
  return m;
}

}  // namespace cairn::eval
