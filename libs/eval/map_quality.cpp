#include "eval/map_quality.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "eval/map_cells.h"

namespace cairn::eval {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

void checkGrid(const core::GridMap& map, const char* what) {
  std::string error;
  if (!map.isValid(&error)) throw std::invalid_argument(std::string(what) + " is not a valid grid: " + error);
  if (map.empty()) throw std::invalid_argument(std::string(what) + " is empty");
}

// Weighted angle statistics; weights all 1 give the plain mean and RMS.
struct AngleAccumulator {
  AngleStats stats;
  double weight = 0, sum = 0, sum_sq = 0;
  void add(double angle_deg, double w) {
    ++stats.count;
    weight += w;
    sum += w * angle_deg;
    sum_sq += w * angle_deg * angle_deg;
    stats.max_deg = std::max(stats.max_deg, angle_deg);
  }
  AngleStats done() const {
    AngleStats s = stats;
    if (weight > 0) {
      s.mean_deg = sum / weight;
      s.rms_deg = std::sqrt(sum_sq / weight);
    }
    return s;
  }
};

}  // namespace

bool MapQualityOptions::isValid(std::string* error) const {
  if (!(tolerance_cells > 0 && tolerance_cells <= 100)) {
    *error = "tolerance_cells must be in (0, 100]";
    return false;
  }
  return walls.isValid(error) && pairs.isValid(error);
}

WallQuality wallQuality(const core::GridMap& map, const std::vector<Wall>& walls, const WallPairOptions& options) {
  WallQuality q;
  for (const int8_t cell : map.cells) q.occupied_cells += isOccupiedCell(cell);
  q.walls = walls.size();
  double sq = 0;
  for (const Wall& wall : walls) {
    q.wall_cells += wall.cells.size();
    q.wall_length_m += wall.length(map.resolution_m);
    for (const auto& p : wall.cells) sq += wall.offset(p) * wall.offset(p);
  }
  if (q.wall_cells > 0) q.straightness_rms_m = std::sqrt(sq / static_cast<double>(q.wall_cells));

  AngleAccumulator parallelism;
  // A wall cell is blurred when it lies within the overlap of a doubled pair it belongs to.
  std::vector<std::vector<bool>> blurred(walls.size());
  for (size_t i = 0; i < walls.size(); ++i) blurred[i].assign(walls[i].cells.size(), false);
  for (const WallPair& pair : findWallPairs(map, walls, options)) {
    if (pair.kind == PairKind::kOpposite) {
      parallelism.add(pair.angle_deg, 1.0);
      continue;
    }
    ++q.doubled_pairs;
    q.doubled.push_back(pair);
    const Eigen::Vector2d along = walls[static_cast<size_t>(pair.first)].direction;
    for (const int w : {pair.first, pair.second}) {
      const auto& cells = walls[static_cast<size_t>(w)].cells;
      for (size_t c = 0; c < cells.size(); ++c) {
        if (std::abs(along.dot(cells[c] - pair.middle)) <= 0.5 * pair.overlap_m) blurred[static_cast<size_t>(w)][c] = true;
      }
    }
  }
  for (const auto& flags : blurred) q.blurred_cells += static_cast<size_t>(std::count(flags.begin(), flags.end(), true));
  q.parallelism = parallelism.done();
  return q;
}

SlopeError slopeError(const std::vector<Wall>& map_walls, double map_resolution_m, const std::vector<Wall>& truth_walls,
                      const Pose2& T_truth_map, double max_offset_m, const WallPairOptions& options) {
  SlopeError s;
  AngleAccumulator error;
  const double max_angle = options.max_angle_deg / kDegPerRad;
  for (const Wall& wall : map_walls) {
    const double length = wall.length(map_resolution_m);
    s.wall_length_m += length;
    const Eigen::Vector2d middle = T_truth_map * wall.at(0.5 * (wall.t_min_m + wall.t_max_m));
    const Eigen::Vector2d direction = T_truth_map.rotation() * wall.direction;
    double best_offset = kInfinity, best_angle = 0;
    for (const Wall& truth : truth_walls) {
      const double angle = angleBetweenRad(direction, truth.direction);
      const double offset = std::abs(truth.offset(middle)), t = truth.along(middle);
      if (angle > max_angle || offset > max_offset_m || t < truth.t_min_m - max_offset_m || t > truth.t_max_m + max_offset_m) continue;
      if (offset < best_offset) {
        best_offset = offset;
        best_angle = angle;
      }
    }
    if (best_offset == kInfinity) continue;
    s.matched_length_m += length;
    error.add(best_angle * kDegPerRad, length);
  }
  s.error = error.done();
  return s;
}

MapQuality evaluateMap(const core::GridMap& map, const core::GridMap* truth, const Pose2& T_truth_map,
                       const MapQualityOptions& options) {
  std::string error;
  if (!options.isValid(&error)) throw std::invalid_argument(error);
  checkGrid(map, "the map");
  MapQuality q;
  const auto map_walls = extractWalls(map, options.walls);
  q.map = wallQuality(map, map_walls, options.pairs);
  if (!truth) return q;
  checkGrid(*truth, "the ground truth");
  const auto truth_walls = extractWalls(*truth, options.walls);
  q.truth = wallQuality(*truth, truth_walls, options.pairs);
  const double tolerance_m = options.tolerance_cells * std::max(map.resolution_m, truth->resolution_m);
  q.match = matchOccupied(map, *truth, T_truth_map, tolerance_m);
  q.slope = slopeError(map_walls, map.resolution_m, truth_walls, T_truth_map,
                       std::max(tolerance_m, options.pairs.max_blur_m), options.pairs);
  return q;
}

}  // namespace cairn::eval
