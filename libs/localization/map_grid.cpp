#include "localization/map_grid.h"

#include <algorithm>

namespace cairn::localization {

mapping::ProbabilityGrid toProbabilityGrid(const LocalizationMap& map) {
  mapping::ProbabilityGridOptions options;
  options.resolution_m = map.resolution_m;
  options.hit_probability = 0.9;
  options.max_probability = 0.9;
  options.miss_probability = 0.1;
  options.min_probability = 0.1;
  const int side = std::max(map.width, map.height);
  const Eigen::Vector2f center(static_cast<float>(map.origin_x_m + 0.5 * side * map.resolution_m),
                               static_cast<float>(map.origin_y_m + 0.5 * side * map.resolution_m));
  mapping::ProbabilityGrid grid(options, center, side);
  const auto near_occupied = [&](int x, int y) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (map.occupied(x + dx, y + dy)) return true;
      }
    }
    return false;
  };
  // One update per pass: a hit then a miss in two passes leaves odds 1, probability 0.5.
  grid.startUpdate();
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int index = grid.flatIndex(Eigen::Array2i(x, y));
      if (map.occupied(x, y) || (map.at(x, y) >= 0 && near_occupied(x, y))) grid.applyHit(index);
      else if (map.at(x, y) == 0) grid.applyMiss(index);
    }
  }
  grid.startUpdate();
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (!map.occupied(x, y) && map.at(x, y) >= 0 && near_occupied(x, y)) {
        grid.applyMiss(grid.flatIndex(Eigen::Array2i(x, y)));
      }
    }
  }
  return grid;
}

}  // namespace cairn::localization
