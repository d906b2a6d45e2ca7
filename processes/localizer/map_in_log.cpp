#include "map_in_log.h"

#include <optional>
#include <stdexcept>

#include "bus/grid_conversion.h"
#include "bus/log_file.h"
#include "cairn/occupancy_grid_t.hpp"

namespace cairn::localizer {

localization::LocalizationMap lastMapInLog(const std::string& log_path, const std::string& channel) {
  bus::LogReader reader(log_path);
  std::optional<cairn::occupancy_grid_t> last;
  while (auto event = reader.next()) {
    if (event->channel != channel) continue;
    cairn::occupancy_grid_t msg;
    if (bus::decodeEvent(event->data, &msg)) last = std::move(msg);
  }
  if (!last) throw std::runtime_error(log_path + ": no " + channel + " message");
  core::GridMap grid{last->width, last->height, last->resolution_m, last->origin_x_m, last->origin_y_m, {}};
  std::string error;
  if (!bus::gridCells(*last, &grid.cells, &error)) throw std::runtime_error(log_path + ": " + channel + ": " + error);
  return localization::fromOccupancyPercent(grid);
}

}  // namespace cairn::localizer
