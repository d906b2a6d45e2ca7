#include "io/map_server.h"
#include "sim/world.h"

namespace cairn::sim {

std::unique_ptr<GridWorld> loadOccupancyMap(const std::string& yaml_path) {
  const core::GridMap map = io::readMapServer(yaml_path);
  std::vector<bool> occupied(map.cells.size());
  for (size_t i = 0; i < map.cells.size(); ++i) occupied[i] = map.cells[i] == 100;
  return std::make_unique<GridWorld>(map.width, map.height, map.resolution_m,
                                     Eigen::Vector2d(map.origin_x_m, map.origin_y_m), std::move(occupied));
}

}  // namespace cairn::sim
