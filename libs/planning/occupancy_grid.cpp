#include "planning/occupancy_grid.h"

#include <stdexcept>

#include "io/map_server.h"

namespace cairn::planning {

OccupancyGrid loadMapFile(const std::string& yaml_path) {
  OccupancyGrid grid = io::readMapServer(yaml_path);
  std::string error;
  if (!grid.isValid(&error)) throw std::runtime_error(yaml_path + ": " + error);
  return grid;
}

}  // namespace cairn::planning
