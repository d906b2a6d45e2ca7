#include "planning/occupancy_grid.h"

#include <cmath>
#include <stdexcept>

#include "io/map_server.h"

namespace cairn::planning {

bool OccupancyGrid::isValid(std::string* error) const {
  if (width < 0 || height < 0) {
    *error = "negative size";
    return false;
  }
  if (cells.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    *error = "cell count does not match width * height";
    return false;
  }
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m) || !std::isfinite(origin_x_m) || !std::isfinite(origin_y_m)) {
    *error = "resolution or origin not finite and positive";
    return false;
  }
  for (const int8_t c : cells) {
    if (c < -1 || c > 100) {
      *error = "cell value outside -1..100";
      return false;
    }
  }
  return true;
}

OccupancyGrid loadMapFile(const std::string& yaml_path) {
  io::MapServerGrid map = io::readMapServer(yaml_path);
  OccupancyGrid grid;
  grid.width = map.width;
  grid.height = map.height;
  grid.resolution_m = map.resolution_m;
  grid.origin_x_m = map.origin_x_m;
  grid.origin_y_m = map.origin_y_m;
  grid.cells = std::move(map.cells);
  std::string error;
  if (!grid.isValid(&error)) throw std::runtime_error(yaml_path + ": " + error);
  return grid;
}

}  // namespace cairn::planning
