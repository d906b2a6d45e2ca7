#include "core/grid_map.h"

#include <cmath>

namespace cairn::core {

Eigen::Array2i GridMap::cellOf(double x_m, double y_m) const {
  return {static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m)),
          static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m))};
}

Eigen::Vector2d GridMap::cellCenter(int x, int y) const {
  return {origin_x_m + (x + 0.5) * resolution_m, origin_y_m + (y + 0.5) * resolution_m};
}

Eigen::Vector2d GridMap::center() const {
  return {origin_x_m + 0.5 * width * resolution_m, origin_y_m + 0.5 * height * resolution_m};
}

bool GridMap::isValid(std::string* error) const {
  if (width < 0 || height < 0) {
    *error = "negative size " + std::to_string(width) + " x " + std::to_string(height);
    return false;
  }
  if (cells.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    *error = "the grid has " + std::to_string(cells.size()) + " cells for " + std::to_string(width) + " x " +
             std::to_string(height);
    return false;
  }
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m) || !std::isfinite(origin_x_m) || !std::isfinite(origin_y_m)) {
    *error = "resolution or origin not finite and positive";
    return false;
  }
  for (const int8_t c : cells) {
    if (c < -1 || c > 100) {
      *error = "cell value " + std::to_string(c) + " outside -1..100";
      return false;
    }
  }
  return true;
}

bool GridMap::operator==(const GridMap& other) const {
  return width == other.width && height == other.height && resolution_m == other.resolution_m &&
         origin_x_m == other.origin_x_m && origin_y_m == other.origin_y_m && cells == other.cells;
}

}  // namespace cairn::core
