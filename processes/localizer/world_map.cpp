#include "world_map.h"

#include <cmath>
#include <stdexcept>


namespace cairn::localizer {

localization::LocalizationMap worldMap(const sim::World& world, const Eigen::Vector2d& reachable_from,
                                       double resolution_m, double margin_m) {
  const auto [lo, hi] = world.bounds();
  localization::LocalizationMap map;
  map.resolution_m = resolution_m;
  map.origin_x_m = lo.x() - margin_m;
  map.origin_y_m = lo.y() - margin_m;
  map.width = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * margin_m) / resolution_m));
  map.height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * margin_m) / resolution_m));
  map.cells.assign(static_cast<size_t>(map.width) * map.height, -1);
  std::vector<bool> wall(map.cells.size(), false);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (!world.isFree(map.cellCenter(x, y), 0.5 * std::sqrt(2.0) * resolution_m)) wall[static_cast<size_t>(y) * map.width + x] = true;
    }
  }
  // Flood the free space from the start; walls met on the way are the map's walls.
  const Eigen::Array2i start = map.cellOf(reachable_from.x(), reachable_from.y());
  std::vector<int> stack;
  if (map.contains(start.x(), start.y())) stack.push_back(start.y() * map.width + start.x());
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    if (map.cells[static_cast<size_t>(i)] != -1) continue;
    if (wall[static_cast<size_t>(i)]) {
      map.cells[static_cast<size_t>(i)] = 100;
      continue;
    }
    map.cells[static_cast<size_t>(i)] = 0;
    const int x = i % map.width, y = i / map.width;
    if (x > 0) stack.push_back(i - 1);
    if (x + 1 < map.width) stack.push_back(i + 1);
    if (y > 0) stack.push_back(i - map.width);
    if (y + 1 < map.height) stack.push_back(i + map.width);
  }
  return map;
}

}  // namespace cairn::localizer
